// The AUV plant (auv_plant.h) of vehicles/remus100.yaml, loaded by the vehicle loader, against
// PythonVehicleSimulator's remus100.dynamics() run unmodified (tests/data/pvs_remus100.json):
// nu_dot and the actuator rates at sampled states, commands and currents; and RK4's order.

#include "uuvtrack/model/auv_plant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/pvs_remus100_fixture.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/model/gnc.h"

namespace uuvtrack {
namespace {

// nu_dot and the actuator rates to this relative error (measured: 5.1e-14)
constexpr double kRel = 1e-12;
using test::close_to_pvs;
using test::json_vector;
using test::pvs_remus100_cases;

const VehicleParameters& remus100() {
  static const VehicleParameters v =
      load_vehicle_file(std::string(UUVTRACK_SOURCE_DIR) + "/vehicles/remus100.yaml");
  return v;
}

AuvActuators actuators(const nlohmann::json& j) {
  const Vec3 v = json_vector<3>(j);
  AuvActuators a(3);
  a << v[0], v[1], v[2];
  return a;
}

AuvState state_of(const nlohmann::json& c) {
  AuvState x;
  x.eta = json_vector<6>(c.at("eta"));
  x.nu = json_vector<6>(c.at("nu"));
  x.a = actuators(c.at("u_actual"));
  return x;
}

TEST(AuvPlant, Remus100FileHasPvsActuatorsInOrder) {
  const AuvPlant plant(remus100());
  ASSERT_EQ(plant.actuator_count(), 3);
  EXPECT_EQ(plant.actuator_names(), (std::vector<std::string>{"delta_rudder", "delta_stern_plane",
                                                              "n"}));
  EXPECT_NEAR(plant.hull().mass(), 31.0293849758, 1e-9);
  EXPECT_NEAR(remus100().m, 31.0293849758, 1e-9);
}

TEST(AuvPlant, DynamicsMatchPvs) {
  const AuvPlant plant(remus100());
  int n = 0;
  for (const auto& c : pvs_remus100_cases("dynamics")) {
    const AuvStateRate r =
        plant.derivative(state_of(c), actuators(c.at("u_control")), test::pvs_current(c));
    EXPECT_TRUE(close_to_pvs(r.nu_dot, json_vector<6>(c.at("nu_dot")), kRel)) << c.dump();
    const Vec3 a_dot(r.a_dot[0], r.a_dot[1], r.a_dot[2]);
    EXPECT_TRUE(close_to_pvs(a_dot, json_vector<3>(c.at("u_actual_dot")), kRel)) << c.dump();
    ++n;
  }
  EXPECT_EQ(n, 60);
}

TEST(AuvPlant, HullOnlyDynamicsMatchPvs) {
  const AuvPlant plant(remus100());
  for (const auto& c : pvs_remus100_cases("hull_only")) {
    const AuvStateRate r =
        plant.derivative(state_of(c), actuators(c.at("u_control")), test::pvs_current(c));
    EXPECT_TRUE(close_to_pvs(r.nu_dot, json_vector<6>(c.at("nu_dot")), kRel)) << c.dump();
  }
}

// The kinematics: eta_dot = J(eta) nu.
TEST(AuvPlant, PoseRateIsJTimesNu) {
  const AuvPlant plant(remus100());
  AuvState x = plant.rest((Vec6() << 1, 2, 3, 0.1, -0.2, 0.3).finished());
  x.nu << 1.2, 0.1, -0.05, 0.02, 0.03, -0.04;
  const AuvStateRate r = plant.derivative(x, x.a, Vec3::Zero());
  const Mat6 J = gnc::eulerang(0.1, -0.2, 0.3);
  EXPECT_LT((r.eta_dot - J * x.nu).cwiseAbs().maxCoeff(), 1e-15);
}

// RK4 of the whole state: halving h cuts the error of a 2 s run by ~16 (fourth order), and a
// full-speed command brings the rpm toward it with the propeller's time constant.
TEST(AuvPlant, Rk4IsFourthOrderOverTheWholeState) {
  const AuvPlant plant(remus100());
  AuvActuators c(3);
  c << 0.1, -0.05, 1200;
  const auto run = [&](double h) {
    AuvState x = plant.rest((Vec6() << 0, 0, 10, 0, 0, 0).finished());
    x.nu[0] = 1.0;
    x.a[2] = 900;
    const int steps = static_cast<int>(std::lround(2.0 / h));
    for (int k = 0; k < steps; ++k) x = plant.rk4_step(x, c, Vec3(0.2, 0.1, 0), h);
    return x;
  };
  const AuvState ref = run(0.0025), coarse = run(0.04), fine = run(0.02);
  const double e_coarse = (coarse.nu - ref.nu).norm() + (coarse.a - ref.a).norm() * 1e-3;
  const double e_fine = (fine.nu - ref.nu).norm() + (fine.a - ref.a).norm() * 1e-3;
  EXPECT_GT(e_coarse / e_fine, 12.0);
  EXPECT_LT(e_coarse / e_fine, 20.0);
  // n(t) = c + (n0 - c) exp(-t / T_n), T_n = 1 s, exactly linear in n: RK4 to ~1e-6 rpm
  EXPECT_NEAR(ref.a[2], 1200 + (900 - 1200) * std::exp(-2.0), 1e-6);
}

TEST(AuvPlant, RefusesAVehicleWithoutAHull) {
  VehicleParameters v = remus100();
  v.hull.reset();
  EXPECT_THROW(AuvPlant{v}, std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
