// Non-finite values (issue 8, class 6): a signal that turns NaN mid-run is named (which
// signal, which DOF, when) instead of "the state became non-finite"; magnitudes that overflow
// the model (eta: [1e308, ...]) are refused at load time naming the key.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli_helpers.h"

using namespace cli_test;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

constexpr int kDiverged = 3;

std::string short_run(const std::string& from, const std::string& to) {
  std::string text = replaced(condition1_text(), "horizon: 60", "horizon: 1");
  return replaced(text, from, to);
}

TEST(CliNonFinite, AReferenceExpressionThatTurnsNanIsNamedWithItsDofAndTime) {
  TempDir tmp;
  // sqrt(0.5 - t) is nan from t = 0.5 s on: the theta component of tau_d.
  const fs::path s = tmp.write("s.yaml", short_run("    - cos2: {a: -12, w: 0.1*pi}", "    - sqrt(0.5-t)"));
  const CliResult r = run_cli({"run", s, "--out", tmp / "out", "--no-plots", "--controller", "bsmc"});
  EXPECT_EQ(r.exit_code, kDiverged) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the reference input tau_d[theta] = sqrt(0.5-t) is nan at t = 0.50"));
  EXPECT_THAT(r.err, Not(HasSubstr("diverged at t = 0.000")));
  const auto metrics = nlohmann::json::parse(read_text(tmp / "out/metrics.json"));
  const std::string cause = metrics["controllers"]["bsmc"]["divergence_cause"];
  EXPECT_THAT(cause, HasSubstr("tau_d[theta] = sqrt(0.5-t)"));
  const double at = metrics["controllers"]["bsmc"]["diverged_at_s"];
  EXPECT_NEAR(at, 0.5, 0.0015);
}

TEST(CliNonFinite, ADisturbanceExpressionThatTurnsNanIsNamed) {
  TempDir tmp;
  const fs::path s = tmp.write("s.yaml", short_run("    - cos: {a: 0.3, w: 0.4*pi, phi: -pi/3}", "    - expr: \"log(0.25-t)\""));
  const CliResult r = run_cli({"run", s, "--out", tmp / "out", "--no-plots", "--controller", "ntsmc"});
  EXPECT_EQ(r.exit_code, kDiverged) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the disturbance delta[psi] = log(0.25-t) is "));
  EXPECT_THAT(r.err, HasSubstr("at t = 0.25"));
}

TEST(CliNonFinite, AStateThatDivergesOnItsOwnIsStillTheState) {
  TempDir tmp;
  // Huge finite gains, no signal at fault.
  const fs::path s = tmp.write("s.yaml", short_run("bsmc: {c1: 1, c2: 2, eps: 1, phi: 0}", "bsmc: {c1: 1e150, c2: 1e150, eps: 1, phi: 0}"));
  const CliResult r = run_cli({"run", s, "--out", tmp / "out", "--no-plots", "--controller", "bsmc"});
  EXPECT_EQ(r.exit_code, kDiverged) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the state became non-finite"));
  EXPECT_THAT(r.err, Not(HasSubstr("tau_d[")));
}

struct MagnitudeCase {
  const char* name;
  const char* from;
  const char* to;
  const char* says;
};

const MagnitudeCase kMagnitudeCases[] = {
    {"eta_1e308", "eta: [15, 7.2", "eta: [1e308, 7.2", ":16: key 'initial.eta[0]': value '1e308': expected a magnitude of at most 1e+06 (m or rad)"},
    {"eta_d_psi", "0.044, 0.066]", "0.044, -1e7]", ":18: key 'initial.eta_d[4]': value '-1e7': expected a magnitude of at most 1e+06 (m or rad)"},
    {"nu", "nu: [0, 0, 0, 0, 0]", "nu: [0, 0, 0, 0, 2e3]", ":17: key 'initial.nu[4]': value '2e3': expected a magnitude of at most 1000 (m/s or rad/s)"},
    {"tau_d_constant", "    - 50\n", "    - 1e300\n", "key 'reference.tau_d[0]': value '1e300': expected a magnitude of at most 1e+09 (N or N m, at t = 0)"},
    {"delta_amplitude", "a: 0.3, w: 0.2*pi", "a: 3e10, w: 0.2*pi", "key 'disturbance.delta[0]'"},
};

void PrintTo(const MagnitudeCase& c, std::ostream* os) { *os << c.name; }
class Magnitude : public ::testing::TestWithParam<MagnitudeCase> {};

TEST_P(Magnitude, ThatOverflowsTheModelIsRefusedAtLoadTime) {
  const MagnitudeCase& c = GetParam();
  TempDir tmp;
  const fs::path s = tmp.condition1_variant("s.yaml", c.from, c.to);
  const CliResult r = run_cli({"run", s, "--out", tmp / "out", "--no-plots"});
  EXPECT_EQ(r.exit_code, kBadInput) << r.err;
  EXPECT_THAT(r.err, HasSubstr(c.says));
  EXPECT_FALSE(fs::exists(tmp / "out"));
  EXPECT_EQ(run_cli({"validate", s}).err, r.err);
}

std::string magnitude_case_name(const ::testing::TestParamInfo<MagnitudeCase>& c) { return c.param.name; }
INSTANTIATE_TEST_SUITE_P(Cli, Magnitude, ::testing::ValuesIn(kMagnitudeCases), magnitude_case_name);

}  // namespace
