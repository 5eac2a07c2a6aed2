// Vehicle checks that single runs lacked (issue 20): an inertia tensor must be symmetric,
// positive definite and satisfy the triangle inequality of its principal moments, the error
// naming `inertia`; `--set vehicle=PATH` resolves as the scenario's own `vehicle:` key does.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/cli_helpers.h"

namespace cli_test {
namespace {

using ::testing::HasSubstr;

const fs::path kRexrov2 = kSourceDir / "vehicles/rexrov2.yaml";
const std::string kRexrovInertia =
    "  - [525.39, -1.44, -33.41]\n  - [-1.44, 794.20, 2.6]\n  - [-33.41, 2.6, 691.23]\n";

/// rexrov2.yaml with its inertia matrix replaced by `rows`.
fs::path rexrov2_with_inertia(const TempDir& tmp, const std::string& rows) {
  return tmp.write("v.yaml", replaced(read_text(kRexrov2), kRexrovInertia, rows));
}

TEST(CliVehicleHostile, ANonSymmetricInertiaIsRefusedNamingIt) {
  TempDir tmp;
  const CliResult r = run_cli(
      {"validate", rexrov2_with_inertia(tmp, "  - [525.39, -1.44, -33.41]\n  - [-1.44, 794.20, "
                                             "2.6]\n  - [33.41, 2.6, 691.23]\n")
                       .string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("key 'inertia'"));
  EXPECT_THAT(r.err, HasSubstr("a symmetric inertia matrix"));
}

TEST(CliVehicleHostile, ANonPositiveDefiniteInertiaNamesInertiaNotM) {
  TempDir tmp;
  const CliResult r = run_cli({"validate", rexrov2_with_inertia(tmp, "  - [500, 0, 0]\n  - [0, "
                                                                     "-800, 0]\n  - [0, 0, 700]\n")
                                               .string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("key 'inertia'"));
  EXPECT_THAT(r.err, HasSubstr("positive definite"));
}

TEST(CliVehicleHostile, PrincipalMomentsMustSatisfyTheTriangleInequality) {
  TempDir tmp;
  // 100 + 200 < 700: no body has these moments.
  CliResult r = run_cli({"validate", rexrov2_with_inertia(tmp, "  - [100, 0, 0]\n  - [0, 200, "
                                                               "0]\n  - [0, 0, 700]\n")
                                         .string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("key 'inertia'"));
  EXPECT_THAT(r.err, HasSubstr("triangle inequality"));
  // The same with the moments given one by one (a 6-DOF vehicle gives all three).
  const std::string bluerov = read_text(kSourceDir / "vehicles/bluerov2-heavy.yaml");
  const fs::path v = tmp.write("b.yaml", replaced(bluerov, "I_z: 0.37", "I_z: 0.6"));
  r = run_cli({"validate", v.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_THAT(r.err, HasSubstr("triangle inequality"));
}

TEST(CliVehicleHostile, SetVehicleResolvesLikeTheScenariosOwnKey) {
  TempDir tmp;
  const std::vector<std::string> base{"run", kCondition1.string(), "--set",
                                      "simulation.horizon=0.3", "--controller", "bsmc",
                                      "--no-plots"};
  std::vector<std::string> absolute = base, relative = base;
  absolute.insert(absolute.end(), {"--set", "vehicle=" + kVehicle.string(), "--out",
                                   (tmp / "abs").string()});
  // condition1.yaml's own key: vehicle: ../../vehicles/paper-auv.yaml
  relative.insert(relative.end(), {"--set", "vehicle=../../vehicles/paper-auv.yaml", "--out",
                                   (tmp / "rel").string()});
  const CliResult a = run_cli(absolute), b = run_cli(relative);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(read_text(tmp / "abs/bsmc.csv"), read_text(tmp / "rel/bsmc.csv"));
  const CliResult plain = run_cli({"run", kCondition1.string(), "--set", "simulation.horizon=0.3",
                                   "--controller", "bsmc", "--no-plots", "--out",
                                   (tmp / "plain").string()});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(read_text(tmp / "plain/bsmc.csv"), read_text(tmp / "rel/bsmc.csv"));
}

}  // namespace
}  // namespace cli_test
