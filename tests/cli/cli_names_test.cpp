// Controller and scenario names become file names and CSV header lines (issue 8, class 1):
// only identifiers [A-Za-z0-9][A-Za-z0-9._-]{0,63} are accepted, at load time, with exit 2
// naming the key; a bad name writes nothing anywhere.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;

namespace {


/// Every file under `dir`, recursively, as paths relative to it.
std::vector<std::string> tree(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.push_back(fs::relative(e.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

struct NameCase {
  const char* name;
  const char* from;
  const char* to;
  const char* says;  // besides "expected a name of 1 to 64 characters"
};

// The controller key is written in YAML's double-quoted form so that "\0" and "\n" are the
// bytes NUL and newline.
const NameCase kNameCases[] = {
    {"parent_path", "  bsmc:\n", "  \"../../x\":\n    type: bsmc\n", "key 'controllers': controller name '../../x'"},
    {"absolute_path", "  bsmc:\n", "  \"/tmp/uuvtrack-abs-x\":\n    type: bsmc\n", "controller name '/tmp/uuvtrack-abs-x'"},
    {"trailing_nul", "  bsmc:\n", "  \"bsmc\\0\":\n    type: bsmc\n", "controller name 'bsmc\\x00'"},
    {"newline", "  bsmc:\n", "  \"bs\\nmc\":\n    type: bsmc\n", "controller name 'bs\\x0amc'"},
    {"empty", "  bsmc:\n", "  \"\":\n    type: bsmc\n", "controller name ''"},
    {"hidden", "  bsmc:\n", "  .bsmc:\n    type: bsmc\n", "controller name '.bsmc'"},
    {"too_long", "  bsmc:\n", "  bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb:\n    type: bsmc\n", "controller name 'bbbbb"},
    {"scenario_name_newline", "name: condition1", "name: \"c1\\n# injected\"", "key 'name': scenario name 'c1\\x0a# injected'"},
    {"scenario_name_path", "name: condition1", "name: ../escape", "key 'name': scenario name '../escape'"},
};

void PrintTo(const NameCase& c, std::ostream* os) { *os << c.name; }

class BadName : public ::testing::TestWithParam<NameCase> {};

TEST_P(BadName, IsRefusedAtLoadTimeAndWritesNothingAnywhere) {
  const NameCase& c = GetParam();
  TempDir tmp;
  const fs::path scenario = tmp.condition1_variant("s.yaml", c.from, c.to);
  fs::create_directories(tmp / "a/b");
  const fs::path out = tmp / "a/b/out";
  const CliResult run = run_cli({"run", scenario, "--out", out, "--no-plots"});
  EXPECT_EQ(run.exit_code, kBadInput) << run.err;
  EXPECT_THAT(run.err, HasSubstr(c.says));
  EXPECT_THAT(run.err, HasSubstr("expected a name of 1 to 64 characters from A-Z a-z 0-9 . _ -"));
  EXPECT_THAT(run.err, HasSubstr(scenario.string() + ":"));
  EXPECT_EQ(tree(tmp.path()), (std::vector<std::string>{"a", "a/b", "s.yaml"}));
  EXPECT_FALSE(fs::exists("/tmp/uuvtrack-abs-x.csv"));
  const CliResult validate = run_cli({"validate", scenario});
  EXPECT_EQ(validate.exit_code, kBadInput) << validate.out;
  EXPECT_EQ(validate.err, run.err);
}

std::string name_case_name(const ::testing::TestParamInfo<NameCase>& c) { return c.param.name; }
INSTANTIATE_TEST_SUITE_P(Cli, BadName, ::testing::ValuesIn(kNameCases), name_case_name);

TEST(CliNames, IdentifiersWithDotsDashesAndUnderscoresAreFine) {
  TempDir tmp;
  const fs::path scenario = tmp.condition1_variant("s.yaml", "  bsmc:\n", "  My_bsmc-2.v1:\n    type: bsmc\n");
  const CliResult r = run_cli({"validate", scenario});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("My_bsmc-2.v1"));
}

TEST(CliNames, AFileStemThatIsNoNameGivesTheNameScenario) {
  TempDir tmp;
  // No `name:` key: the name comes from the file's stem, which here has a space.
  const fs::path scenario = tmp.condition1_variant("my run.yaml", "name: condition1\n", "");
  const CliResult r = run_cli({"validate", scenario});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("ok (scenario file: 'scenario'"));
}

}  // namespace
