// load_controller_config_text (a controller's body on its own, as the Python binding gives it)
// checks what a scenario's `controllers:` entry checks, with the same messages; and
// prepare_output_dir, the output-folder check of the CLI and the Python package.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/test_support.h"
#include "uuvtrack/control/laws/bsmc.h"
#include "uuvtrack/control/laws/ntsmc.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {
namespace {

using ::testing::StartsWith;

std::string error_of(const std::string& name, const std::string& text) {
  try {
    load_controller_config_text(name, text, "<gains>", test::paper_vehicle());
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << text;
  return "";
}

TEST(ControllerConfigText, GivesWhatTheScenarioLoaderGives) {
  const std::string body =
      R"({"type": "fdo-ntsmc", "ntsmc": {"kappa": 3.0, "q": [7, 7, 7, 9, 9]}, "fdo": {"L": 20}})";
  const ControllerConfig c =
      load_controller_config_text("mine", body, "<gains>", test::paper_vehicle());
  const Scenario s =
      test::paper_scenario_with(1, "controllers:\n", "controllers:\n  mine: " + body + "\n");
  const ControllerConfig* f = s.find_controller("mine");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(c.name, "mine");
  EXPECT_EQ(c.type, "fdo-ntsmc");
  EXPECT_EQ(c.type, f->type);
  EXPECT_EQ(c.gains.at("ntsmc", "q"), f->gains.at("ntsmc", "q"));
  EXPECT_EQ(c.gains.at("ntsmc", "kappa"), f->gains.at("ntsmc", "kappa"));
  EXPECT_EQ(c.gains, f->gains);
  EXPECT_EQ(c.gains.at("ntsmc", "p"), NtsmcGains{}.p);
  EXPECT_EQ(c.gains.at("fdo", "L"), Vec6::Constant(20));
  EXPECT_EQ(c.gains.at("fdo", "beta1"), FdoGains{}.beta1);
}

TEST(ControllerConfigText, EmptyTextOrNoTypeIsTheNamesDefaults) {
  const ControllerConfig c =
      load_controller_config_text("bsmc", "", "<gains>", test::paper_vehicle());
  EXPECT_EQ(c.type, "bsmc");
  EXPECT_EQ(c.gains.at("bsmc", "eps"), BsmcGains{}.eps);
  EXPECT_EQ(
      load_controller_config_text("ntsmc", "{ntsmc: {k: 3}}", "<gains>", test::paper_vehicle())
          .gains.at("ntsmc", "k"),
      Vec6::Constant(3));
}

TEST(ControllerConfigText, MessagesNameTheOriginAndTheKeyInTheBody) {
  EXPECT_EQ(error_of("ntsmc", R"({"ntsmc": {"q": 11}})"),
            "<gains>: key 'ntsmc.q': value '11': expected q/p in (1, 2) (got q/p = 11/5 = 2.2 "
            "for x)");
  EXPECT_EQ(error_of("fdo-ntsmc", R"({"ntsmc": {"p": 4}})"),
            "<gains>: key 'ntsmc.p': value '4': expected an odd positive integer (or a list of 5)");
  EXPECT_EQ(error_of("ntsmc", R"({"ntsmc": {"alpha": [0.7, 0.7, 0.7, 1, 0.7]}})"),
            "<gains>: key 'ntsmc.alpha[3]': value '1': expected a number in (0, 1)");
  EXPECT_EQ(error_of("bsmc", R"({"bsmc": {"eps": -1}})"),
            "<gains>: key 'bsmc.eps': value '-1': expected a gain >= 0 (or a list of 5)");
  EXPECT_EQ(error_of("fdo-ntsmc", R"({"fdo": {"L": 0}})"),
            "<gains>: key 'fdo.L': value '0': expected a positive gain (or a list of 5)");
  EXPECT_EQ(error_of("bsmc", R"({"fdo": {"L": 30}})"),
            "<gains>: unknown key 'fdo': expected one of: type, bsmc, model");
  EXPECT_EQ(error_of("ntsmc", R"({"ntsmc": {"kapa": 1}})"),
            "<gains>: unknown key 'ntsmc.kapa': did you mean 'kappa'? expected one of: p, q, k, "
            "alpha, kappa");
  EXPECT_EQ(error_of("x", R"({"type": "foo"})"),
            "<gains>: key 'type': unknown controller 'foo': expected one of: fdo-ntsmc, ntsmc, "
            "bsmc, pid, computed-torque, ismc, super-twisting, adrc");
  EXPECT_THAT(error_of("x", "[1, 2]"), StartsWith("<gains>: expected a map of keys"));
  EXPECT_THAT(error_of("x", "{a: [}"), StartsWith("<gains>:1:"));
}

TEST(ControllerConfigText, SeveralLinesGiveLineNumbers) {
  EXPECT_THAT(error_of("bsmc", "bsmc:\n  c1: 1\n  c2: -2\n"),
              StartsWith("<gains>:3: key 'bsmc.c2': value '-2': expected a positive gain"));
}

TEST(ControllerGainSections, AreTheKeysOfEachType) {
  const auto sections = controller_gain_sections("fdo-ntsmc");
  ASSERT_EQ(sections.size(), 2u);
  EXPECT_EQ(sections[0].name, "ntsmc");
  EXPECT_EQ(sections[0].keys, (std::vector<std::string>{"p", "q", "k", "alpha", "kappa"}));
  EXPECT_EQ(sections[1].name, "fdo");
  EXPECT_EQ(sections[1].keys, (std::vector<std::string>{"beta1", "beta2", "beta3", "L"}));
  ASSERT_EQ(controller_gain_sections("bsmc").size(), 1u);
  EXPECT_EQ(controller_gain_sections("bsmc")[0].keys,
            (std::vector<std::string>{"c1", "c2", "eps", "phi"}));
  EXPECT_TRUE(controller_gain_sections("foo").empty());
}

class PrepareOutputDir : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl =
        (std::filesystem::temp_directory_path() / "uuvtrack-out-test-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path dir_;
};

TEST_F(PrepareOutputDir, CreatesTheParentsAndLeavesNothingBehind) {
  // The folder itself appears only when a run's staging folder is swapped in (output_folder.h).
  const std::filesystem::path out = dir_ / "a" / "b";
  prepare_output_dir(out);
  EXPECT_TRUE(std::filesystem::is_directory(dir_ / "a"));
  EXPECT_TRUE(std::filesystem::is_empty(dir_ / "a"));
  std::filesystem::create_directories(out);
  prepare_output_dir(out);  // an existing empty folder is fine
  EXPECT_TRUE(std::filesystem::is_empty(out));
  std::ofstream(out / "notes.txt") << "mine";
  EXPECT_THROW(prepare_output_dir(out), InputError);  // not a uuvtrack output folder
  std::ofstream(out / ".uuvtrack-output") << "";
  prepare_output_dir(out);  // an earlier output is fine
}

TEST_F(PrepareOutputDir, AFileIsAnInputErrorNamingTheLabelAndThePath) {
  const std::filesystem::path file = dir_ / "file";
  std::ofstream(file) << "";
  try {
    prepare_output_dir(file);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "output folder " + file.string() + ": exists and is not a directory");
  }
  try {
    prepare_output_dir(file / "sub", "--out");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                StartsWith("--out " + (file / "sub").string() + ": cannot create the directory"));
  }
}

}  // namespace
}  // namespace uuvtrack
