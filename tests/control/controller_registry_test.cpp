// The controller registry: every type's gains have a rule, a default inside their tuning bounds
// and a factory; the loader, controller_gain_sections and metrics.json follow it; and a
// controller registered at run time (here, in this test) is loaded, checked, run and reported
// like a built-in one.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>

#include <nlohmann/json.hpp>

#include "support/test_support.h"
#include "uuvtrack/control/controller_factory.h"
#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/control/laws/fdo.h"
#include "uuvtrack/control/laws/ntsmc.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

using ::testing::HasSubstr;

TEST(ControllerRegistry, EveryGainHasARuleADefaultInsideItsBoundsAndAUnit) {
  ASSERT_GE(controller_registry().size(), 3u);
  for (const ControllerType& t : controller_registry()) {
    SCOPED_TRACE(t.name);
    EXPECT_TRUE(t.make);
    EXPECT_FALSE(t.summary.empty());
    for (const GainSectionSpec& s : t.sections)
      for (const GainSpec& g : s.gains) {
        SCOPED_TRACE(s.name + "." + g.key);
        EXPECT_TRUE(g.allows(g.default_value));
        EXPECT_FALSE(g.unit.empty());
        if (!g.is_integer()) {
          EXPECT_LT(g.lower, g.upper);
          EXPECT_LE(g.lower, g.default_value);
          EXPECT_GE(g.upper, g.default_value);
          EXPECT_TRUE(g.allows(g.lower));
          EXPECT_TRUE(g.allows(g.upper));
        }
      }
    // The sections the loader and the bindings see are the registry's.
    const auto sections = controller_gain_sections(t.name);
    ASSERT_EQ(sections.size(), t.sections.size());
    for (size_t i = 0; i < sections.size(); ++i) {
      EXPECT_EQ(sections[i].name, t.sections[i].name);
      ASSERT_EQ(sections[i].keys.size(), t.sections[i].gains.size());
      for (size_t k = 0; k < sections[i].keys.size(); ++k)
        EXPECT_EQ(sections[i].keys[k], t.sections[i].gains[k].key);
    }
  }
}

TEST(ControllerRegistry, RulesSayWhatTheyAllow) {
  GainSpec odd{"p", GainRule::kOddPositiveInteger, 5, "1", 0, 0, "", ""};
  EXPECT_TRUE(odd.allows(1));
  EXPECT_TRUE(odd.allows(7));
  EXPECT_FALSE(odd.allows(4));
  EXPECT_FALSE(odd.allows(-3));
  EXPECT_FALSE(odd.allows(2.5));
  GainSpec unit{"a", GainRule::kOpenUnitInterval, 0.5, "1", 0.1, 0.9, "", ""};
  EXPECT_FALSE(unit.allows(0));
  EXPECT_FALSE(unit.allows(1));
  EXPECT_TRUE(unit.allows(0.999));
  GainSpec nonneg{"e", GainRule::kNonNegative, 0, "1", 0, 1, "", ""};
  EXPECT_TRUE(nonneg.allows(0));
  EXPECT_FALSE(nonneg.allows(-1e-12));
  GainSpec pos{"k", GainRule::kPositive, 1, "1", 0.1, 2, "", ""};
  EXPECT_FALSE(pos.allows(0));
  EXPECT_FALSE(pos.allows(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(pos.expected_text(), "a positive gain");
  EXPECT_EQ(nonneg.expected_text(), "a gain >= 0");
}

/// A law's gains, as a new law would describe them: the struct and its table, nothing else.
struct TwoGains {
  Vec6 a = Vec6::Constant(2.0);  ///< 1/s
  Vec6 b = Vec6::Zero();         ///< 1/s^2
};
constexpr auto kTwoGainFields = std::to_array<GainField<TwoGains>>({
    {"a", &TwoGains::a, GainRule::kPositive, "1/s", 0.5, 9, "", "first"},
    {"b", &TwoGains::b, GainRule::kNonNegative, "1/s^2", 0, 4, "b >= 0, please", "second"},
});

TEST(ControllerRegistry, AGainsTableIsTheSectionAndItsReader) {
  const GainSectionSpec section = gain_section("two", kTwoGainFields);
  EXPECT_EQ(section.name, "two");
  ASSERT_EQ(section.gains.size(), 2u);
  EXPECT_EQ(section.gains[0].key, "a");
  EXPECT_EQ(section.gains[0].default_value, 2.0);  // the struct's default
  EXPECT_EQ(section.gains[0].unit, "1/s");
  EXPECT_EQ(section.gains[0].upper, 9.0);
  EXPECT_EQ(section.gains[0].expected_text(), "a positive gain");
  EXPECT_EQ(section.gains[1].default_value, 0.0);
  EXPECT_EQ(section.gains[1].rule, GainRule::kNonNegative);
  EXPECT_EQ(section.gains[1].expected_text(), "b >= 0, please");
  EXPECT_EQ(section.gains[1].description, "second");

  GainValues values;
  values.set("two", "a", Vec6::LinSpaced(1, 6));
  values.set("two", "b", Vec6::Constant(0.25));
  const TwoGains g = gains_from(values, "two", kTwoGainFields);
  EXPECT_EQ(g.a, Vec6::LinSpaced(1, 6));
  EXPECT_EQ(g.b, Vec6::Constant(0.25));
}

TEST(ControllerRegistry, EveryBuiltInSectionIsItsLawsTable) {
  // The registry's sections are made from the tables next to the gains structs, key for key.
  const auto keys = [](const GainSectionSpec& s) {
    std::vector<std::string> out;
    for (const GainSpec& g : s.gains) out.push_back(g.key);
    return out;
  };
  const ControllerType* fdo_ntsmc = find_controller_type("fdo-ntsmc");
  ASSERT_NE(fdo_ntsmc, nullptr);
  ASSERT_EQ(fdo_ntsmc->sections.size(), 2u);
  EXPECT_EQ(keys(fdo_ntsmc->sections[0]), keys(gain_section("ntsmc", kNtsmcGainFields)));
  EXPECT_EQ(keys(fdo_ntsmc->sections[1]), keys(gain_section("fdo", kFdoGainFields)));
  EXPECT_EQ(fdo_ntsmc->sections[1].gains[3].default_value, FdoGains{}.L[0]);
  const GainValues d = fdo_ntsmc->defaults();
  EXPECT_EQ(ntsmc_gains(d).kappa, NtsmcGains{}.kappa);
  EXPECT_EQ(fdo_gains(d).beta3, FdoGains{}.beta3);
}

/// A user's controller: a computed-torque PD with its own section `pd: {kp, kd}`.
class TestPd final : public Controller {
 public:
  TestPd(const Vec6& kp, const Vec6& kd) : kp_(kp), kd_(kd) {}
  void reset() override { s_.setZero(); }
  Vec6 compute(const TrackingError& e) override {
    Vec6 a = Vec6::Zero();
    for (int i : e.dofs) a[i] = -e.Theta_e[i] - kd_[i] * e.omega_e[i] - kp_[i] * e.eta_e[i];
    return e.force_for(a);
  }

 private:
  Vec6 kp_, kd_;
};

ControllerType test_pd_type() {
  return {"test-pd",
          "a PD registered by a test",
          {{"pd",
            {{"kp", GainRule::kPositive, 1.0, "1/s^2", 0.01, 100, "", "test gain"},
             {"kd", GainRule::kPositive, 2.0, "1/s", 0.01, 100, "", "test gain"}}}},
          [](const GainValues& g) {
            return std::make_unique<TestPd>(g.at("pd", "kp"), g.at("pd", "kd"));
          },
          nullptr};
}

class Registered : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!find_controller_type("test-pd")) register_controller(test_pd_type());
  }
};

TEST_F(Registered, ATypeRegisteredAtRunTimeIsLoadedRunAndReported) {
  EXPECT_TRUE(is_controller_type("test-pd"));
  EXPECT_EQ(controller_types().back(), "test-pd");
  Scenario s = test::paper_scenario_with(
      1, "controllers:\n",
      "controllers:\n  mine: {type: test-pd, pd: {kp: 4, kd: [4, 4, 4, 4, 4]}}\n");
  const ControllerConfig* c = s.find_controller("mine");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->gains.at("pd", "kp"), Vec6::Constant(4));
  for (int i : s.dofs()) EXPECT_EQ(c->gains.at("pd", "kd")[i], 4.0);
  s.simulation.horizon_s = 5;
  const RunResult r = simulate(s, *c);
  EXPECT_EQ(r.status, RunStatus::Ok);
  // a stabilising PD: the error at 5 s is below the initial one on every DOF
  for (int i : r.dofs)
    EXPECT_LT(std::abs(r.log.back().eta_e[i]), std::abs(r.log.front().eta_e[i])) << i;
  const auto j = nlohmann::json::parse(metrics_json(s, {r}));
  EXPECT_EQ(j["scenario"]["controllers"]["mine"]["type"], "test-pd");
  EXPECT_EQ(j["scenario"]["controllers"]["mine"]["gains"]["pd"]["kp"],
            nlohmann::json::array({4.0, 4.0, 4.0, 4.0, 4.0}));
  EXPECT_EQ(j["scenario"]["controllers"]["mine"]["gains"]["pd"]["kd"][0], 4.0);
}

TEST_F(Registered, ItsGainsAreCheckedByTheirRules) {
  try {
    load_controller_config_text("mine", "{type: test-pd, pd: {kp: -1}}", "<gains>",
                                test::paper_vehicle());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "<gains>: key 'pd.kp': value '-1': expected a positive gain (or a list of 5)");
  }
  try {
    load_controller_config_text("mine", "{type: test-pd, pid: {kp: 1}}", "<gains>",
                                test::paper_vehicle());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "<gains>: unknown key 'pid': did you mean 'pd'? expected one of: type, pd, model");
  }
}

TEST(ControllerRegistry, AListHandedOutStaysAsItWasWhileAnotherTypeIsRegistered) {
  // A study's workers read the registry while the program may still register: the list a
  // reader holds, and the types in it, do not change or move under it (the old registry grew
  // in place: the list held here grew by one).
  const std::vector<ControllerType>& before = controller_registry();
  const size_t size = before.size();
  const ControllerType* pid = find_controller_type("pid");
  ASSERT_NE(pid, nullptr);
  ControllerType another = test_pd_type();
  another.name = "test-pd-late";
  std::thread reader([&] {
    for (int k = 0; k < 2000; ++k) {
      const std::vector<ControllerType>& now = controller_registry();
      ASSERT_GE(now.size(), size);
      ASSERT_EQ(now.front().name, "fdo-ntsmc");
    }
  });
  register_controller(another);
  reader.join();
  EXPECT_EQ(before.size(), size);
  EXPECT_EQ(pid->name, "pid");  // still valid (the sanitized suite would see a freed one)
  EXPECT_EQ(find_controller_type("pid")->name, "pid");
  EXPECT_EQ(controller_registry().size(), size + 1);
  EXPECT_EQ(controller_registry().back().name, "test-pd-late");
}

TEST(ControllerRegistry, RefusesATakenNameABadDefaultOrNoFactory) {
  ControllerType t = test_pd_type();
  t.name = "bsmc";
  EXPECT_THROW(register_controller(t), std::invalid_argument);
  t = test_pd_type();
  t.name = "bad-default";
  t.sections[0].gains[0].default_value = -1;
  EXPECT_THROW(register_controller(t), std::invalid_argument);
  t = test_pd_type();
  t.name = "bad-bounds";
  t.sections[0].gains[0].upper = 0.5;  // below the default 1
  EXPECT_THROW(register_controller(t), std::invalid_argument);
  t = test_pd_type();
  t.name = "no-make";
  t.make = nullptr;
  EXPECT_THROW(register_controller(t), std::invalid_argument);
  EXPECT_FALSE(is_controller_type("bad-default"));
  EXPECT_FALSE(is_controller_type("no-make"));
}

TEST(ControllerRegistry, TheShippedScenariosWithTheNewTypesLoad) {
  const std::string dir = UUVTRACK_SOURCE_DIR "/scenarios/";
  const Scenario all = load_scenario_file(dir + "baselines/condition1.yaml");
  ASSERT_EQ(all.controllers.size(), 8u);
  for (size_t k = 0; k < all.controllers.size(); ++k)
    EXPECT_EQ(all.controllers[k].type, controller_registry()[k].name);
  for (int n = 1; n <= 3; ++n) {
    const Scenario c =
        load_scenario_file(dir + "paper-calibrated/condition" + std::to_string(n) + ".yaml");
    // FDO-NTSMC keeps the paper's gains; the baselines' are calibrated (not the defaults).
    EXPECT_EQ(c.find_controller("fdo-ntsmc")->gains.at("ntsmc", "kappa")[kX], 3.6);
    EXPECT_NE(c.find_controller("bsmc")->gains.at("bsmc", "c1")[kX], 1.0);
    EXPECT_NE(c.find_controller("ntsmc")->gains.at("ntsmc", "kappa")[kX], 3.6);
  }
}

TEST(ControllerRegistry, MakeControllerFillsGainsAConfigLacksWithDefaults) {
  ControllerConfig c;
  c.type = "bsmc";
  c.model = test::paper_vehicle();
  EXPECT_NE(make_controller(c), nullptr);
  c.type = "nope";
  EXPECT_THROW(make_controller(c), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
