// The real plant in the closed loop (src/simulation/simulation.cpp): the current through nu_r at every RK
// stage, the sensors between the truth and the controller, the actuator delay, thrust allocation
// and limits between the controller and the plant, and the seeds.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "support/test_support.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"
#include "uuvtrack/actuation/thrust_allocation.h"

namespace uuvtrack {
namespace {

using test::kSource;

/// Commands nothing: the vehicle moves under its own dynamics and the current alone.
class ZeroController final : public Controller {
 public:
  void reset() override {}
  Vec6 compute(const TrackingError&) override { return Vec6::Zero(); }
};

/// Records what it measures at every control instant and commands a surge force step.
class RecordingController final : public Controller {
 public:
  RecordingController(long step_at, double force) : step_at_(step_at), force_(force) {
    seen_eta.reserve(10000);
  }
  void reset() override {}
  Vec6 compute(const TrackingError& e) override {
    seen_eta.push_back(e.eta);
    Vec6 tau = Vec6::Zero();
    if (static_cast<long>(seen_eta.size()) - 1 >= step_at_) tau[kX] = force_;
    return tau;
  }
  std::vector<Vec6> seen_eta;  ///< e.eta at control instant k

 private:
  long step_at_;
  double force_;
};

/// A scenario around the BlueROV2 Heavy (vehicles/bluerov2-heavy.yaml) with a circle reference;
/// `extra` is appended to its text (plant sections, seed).
Scenario bluerov2_scenario(const std::string& simulation, const std::string& extra = "") {
  const std::string text = "name: plant-loop-test\nvehicle: vehicles/bluerov2-heavy.yaml\n" +
                           simulation +
                           "initial: {eta: [2, 0, 1, 0, 0, 1.5708], nu: [0, 0, 0, 0, 0, 0]}\n"
                           "reference:\n"
                           "  circle: {center: [0, 0, 1], radius: 2, period: 60}\n"
                           "controllers:\n"
                           "  fdo-ntsmc:\n"
                           "    ntsmc: {p: 5, q: 7, k: 2, alpha: 0.9, kappa: 8}\n"
                           "    fdo: {L: 1}\n"
                           "  bsmc:\n"
                           "    bsmc: {c1: 1, c2: 3, eps: 1, phi: 0.1}\n" +
                           extra;
  return load_scenario_text(text, "plant_loop_test", kSource);
}

/// The scenario with another vehicle as plant, reference model and every controller's model.
void use_vehicle(Scenario& s, const VehicleParameters& v) {
  s.vehicle = v;
  s.reference.model = v;
  for (ControllerConfig& c : s.controllers) c.model = v;
}

/// A vehicle in equilibrium at rest and upright: weight = buoyancy, buoyancy right above gravity.
VehicleParameters neutral(VehicleParameters v) {
  v.B = v.W;
  v.r_B = v.r_G + Vec3(0, 0, -0.05);
  return v;
}

RunResult run_with(const Scenario& s, std::unique_ptr<Controller> controller,
                   std::uint64_t run_index = 0) {
  Simulation sim(s, s.controllers.front(), std::move(controller), run_index);
  while (sim.step()) {
  }
  return sim.result();
}

Vec3 ned_velocity(const VehicleModel& model, const LogRow& row) {
  return model.J_times(Attitude(row.eta), row.nu).head<3>();
}

// Fossen (2021, ch. 10.3): in an irrotational current that is constant in NED, the motion
// relative to the water is the motion in still water. Without force, a vehicle started with
// nu = nu_0 + nu_c(eta_0) in a current v_c follows eta(t) = eta_still(t) + [v_c t; 0]. The
// vehicle has a full added-mass matrix and spins, so the M_A nu_c_dot term is exercised (without
// it the two runs part by centimetres).
TEST(PlantLoop, InACurrentTheMotionRelativeToTheWaterIsTheStillWaterMotion) {
  const Vec3 v_c(0.25, -0.15, 0.05);  // m/s, NED
  Scenario still = bluerov2_scenario(
      "simulation: {horizon: 20, plant_step: 0.001, "
      "control_period: 0.01, log_decimation: 10}\n");
  use_vehicle(still, test::full_vehicle());
  still.initial.eta << 1, 2, 3, 0.2, -0.1, 0.5;
  still.initial.nu << 0.3, -0.2, 0.1, 0.4, -0.3, 0.6;
  Scenario current = still;
  const double speed = v_c.norm();
  current.environment.current.speed.mean = speed;
  current.environment.current.beta.mean = std::atan2(v_c.y(), v_c.x());
  current.environment.current.alpha.mean = std::asin(v_c.z() / speed);
  const VehicleModel model(still.vehicle);
  Vec6 v_c6 = Vec6::Zero();
  v_c6.head<3>() = v_c;
  current.initial.nu += model.J_inv_times(Attitude(still.initial.eta), v_c6);

  const RunResult a = run_with(still, std::make_unique<ZeroController>());
  const RunResult b = run_with(current, std::make_unique<ZeroController>());
  ASSERT_EQ(a.log.size(), b.log.size());
  double worst = 0, moved = 0;
  for (size_t k = 0; k < a.log.size(); ++k) {
    const LogRow &ra = a.log[k], &rb = b.log[k];
    Vec6 drift = Vec6::Zero();
    drift.head<3>() = v_c * ra.t;
    worst = std::max(worst, (rb.eta - ra.eta - drift).cwiseAbs().maxCoeff());
    const Vec6 nu_c = model.J_inv_times(Attitude(rb.eta), v_c6);
    worst = std::max(worst, (rb.nu - nu_c - ra.nu).cwiseAbs().maxCoeff());
    EXPECT_NEAR((rb.v_c - v_c).norm(), 0.0, 1e-15);
    moved = std::max(moved, (ra.eta - a.log.front().eta).cwiseAbs().tail<3>().maxCoeff());
  }
  EXPECT_GT(moved, 0.2) << "the vehicle must turn for the test to mean something";
  EXPECT_LT(worst, 1e-9);
}

// With tau = 0 and damping, a vehicle at rest in a current comes to move with the water:
// R(Theta) nu -> v_c and the angular velocity -> 0.
TEST(PlantLoop, WithoutForceADampedVehicleDriftsWithTheCurrent) {
  Scenario s = bluerov2_scenario(
      "simulation: {horizon: 150, plant_step: 0.002, control_period: 0.01, log_decimation: 100}\n",
      "environment: {current: {speed: 0.3, direction: 0.7, vertical_angle: 0.1}}\n");
  use_vehicle(s, neutral(test::full_vehicle()));
  s.initial.eta << 0, 0, 5, 0, 0, 0.3;
  s.initial.nu.setZero();
  const Vec3 v_c =
      0.3 * Vec3(std::cos(0.1) * std::cos(0.7), std::cos(0.1) * std::sin(0.7), std::sin(0.1));
  const RunResult r = run_with(s, std::make_unique<ZeroController>());
  const VehicleModel model(s.vehicle);
  const Vec3 start = ned_velocity(model, r.log.front());
  const Vec3 end = ned_velocity(model, r.log.back());
  EXPECT_NEAR(start.norm(), 0.0, 1e-15);
  EXPECT_LT((end - v_c).norm(), 1e-6) << end.transpose() << " vs " << v_c.transpose();
  EXPECT_LT(r.log.back().nu.tail<3>().norm(), 1e-6);
}

// Measurement and actuator delays, whole control periods, exactly: a surge force commanded from
// period 50 on reaches the plant at 52 (actuator delay 2), moves the vehicle during period 52
// (its pose differs from rest from instant 53 on), and the controller, whose measurements are 3
// periods late, first sees the vehicle move at instant 56. Every measurement is the true pose of
// 3 periods before, bit for bit.
TEST(PlantLoop, DelaysAreWholeControlPeriodsExactly) {
  Scenario s = bluerov2_scenario(
      "simulation: {horizon: 1, plant_step: 0.001, control_period: 0.01, log_decimation: 1}\n",
      "sensors: {pose: {delay: 0.03}, velocity: {delay: 0.03}}\n"
      "actuator: {delay: 0.02}\n");
  VehicleParameters v = neutral(s.vehicle);
  v.thrusters.clear();  // tau itself reaches the plant, so that the step is exactly 10 N
  use_vehicle(s, v);
  s.initial.eta << 1, 2, 3, 0, 0, 0;
  auto owned = std::make_unique<RecordingController>(50, 10.0);
  RecordingController* recorder = owned.get();
  Simulation sim(s, s.controllers.front(), std::move(owned));  // owns the recorder
  while (sim.step()) {
  }
  const RunResult r = sim.result();
  ASSERT_EQ(recorder->seen_eta.size(), 100u);
  ASSERT_EQ(r.log.size(), 101u);  // every control instant and the horizon
  for (long k = 0; k < 100; ++k) {
    const LogRow& row = r.log[static_cast<size_t>(k)];
    EXPECT_EQ(row.tau[kX], k < 52 ? 0.0 : 10.0) << "k = " << k;
    EXPECT_EQ(row.tau_cmd[kX], k < 50 ? 0.0 : 10.0) << "k = " << k;
    if (k <= 52)
      EXPECT_EQ(row.eta, s.initial.eta) << "k = " << k;
    else
      EXPECT_GT(row.eta[kX], s.initial.eta[kX]) << "k = " << k;
    const Vec6& seen = recorder->seen_eta[static_cast<size_t>(k)];
    EXPECT_EQ(seen, r.log[static_cast<size_t>(std::max(0L, k - 3))].eta) << "k = " << k;
    EXPECT_EQ(seen[kX] != s.initial.eta[kX], k >= 56) << "k = " << k;
  }
}

// Thruster dynamics in the loop: each plant step first advances the thrusters, then the plant.
// A surge command held from t = 0 gives every thruster f_cmd (1 - exp(-t/T)) after the plant
// step that starts at t - h, and the row of control instant k logs the force of its first
// plant step (t = (10 k + 1) h); the plant receives B f.
TEST(PlantLoop, ThrusterLagsAreSteppedAtEveryPlantStep) {
  Scenario s = bluerov2_scenario(
      "simulation: {horizon: 0.5, plant_step: 0.001, control_period: 0.01, log_decimation: 1}\n");
  VehicleParameters v = neutral(s.vehicle);
  const double T = 0.05;  // s
  for (Thruster& t : v.thrusters) t.time_constant = T;
  use_vehicle(s, v);
  const Vec6 tau_cmd = (Vec6() << 10, 0, 0, 0, 0, 0).finished();
  const ThrustVector f_cmd = ThrustAllocator(v.thrusters).allocate(tau_cmd).f;
  Simulation sim(s, s.controllers.front(), std::make_unique<RecordingController>(0, 10.0));
  while (sim.step()) {
  }
  const RunResult r = sim.result();
  const ThrustMatrix B = thrust_configuration_matrix(v.thrusters);
  ASSERT_EQ(r.log.size(), 51u);
  for (size_t k = 0; k < 50; ++k) {
    const double t = (10.0 * static_cast<double>(k) + 1.0) * 0.001;
    const ThrustVector expected = f_cmd * -std::expm1(-t / T);
    EXPECT_LT((r.log[k].f - expected).cwiseAbs().maxCoeff(), 1e-12) << "k = " << k;
    EXPECT_LT((r.log[k].tau - B * r.log[k].f).norm(), 1e-12) << "k = " << k;
  }
  EXPECT_GT(r.log[49].f.cwiseAbs().maxCoeff(), 0.99 * f_cmd.cwiseAbs().maxCoeff());
}

/// The scenario of scenarios/bluerov2/helix-real-plant.yaml (thrusters, current, noise, 10 Hz,
/// 50 ms) over `horizon` seconds.
Scenario helix_real_plant(double horizon) {
  Scenario s = load_scenario_file(kSource + "/scenarios/bluerov2/helix-real-plant.yaml");
  s.simulation.horizon_s = horizon;
  return s;
}

// With the paper's observer gain (L = 30) FDO-NTSMC saturates the thrusters in this scenario
// (docs/plant.md): the limits bind, and no thruster ever exceeds them. The plant receives
// B f, and a feasible command is the wrench the thrusters make.
TEST(PlantLoop, ThrusterLimitsAreNeverExceededInClosedLoop) {
  Scenario s = helix_real_plant(30);
  s.simulation.log_decimation = 1;
  ControllerConfig c = *s.find_controller("fdo-ntsmc");
  c.gains.set("fdo", "L", Vec6::Constant(30.0));
  Simulation sim(s, c);
  while (sim.step()) {
  }
  const RunResult r = sim.result();
  ASSERT_EQ(r.status, RunStatus::Ok);
  const ThrustMatrix B = thrust_configuration_matrix(s.vehicle.thrusters);
  const Vec6 tau_max = *s.tau_max;
  long feasible_rows = 0;
  for (const LogRow& row : r.log) {
    ASSERT_EQ(row.f.size(), 8);
    for (Eigen::Index i = 0; i < 8; ++i) {
      EXPECT_LE(row.f[i], s.vehicle.thrusters[static_cast<size_t>(i)].f_max);
      EXPECT_GE(row.f[i], s.vehicle.thrusters[static_cast<size_t>(i)].f_min);
    }
    const Vec6 wrench = B * row.f;
    EXPECT_LT((row.tau - wrench).norm(), 1e-9);
    if (row.residual.norm() < 1e-9) {
      ++feasible_rows;
      const Vec6 boxed = row.tau_cmd.cwiseMax(-tau_max).cwiseMin(tau_max);
      EXPECT_LT((row.tau - boxed).norm(), 1e-9 * (1 + boxed.norm()));
    }
  }
  for (Eigen::Index i = 0; i < 8; ++i)
    EXPECT_LE(r.thruster_metrics.max_abs_force[i], 40.2);  // at every plant step
  EXPECT_GT(r.thruster_metrics.fraction_saturated, 0.1) << "the limits must bind";
  EXPECT_GT(r.thruster_metrics.max_residual_norm, 1.0) << "some commands must be infeasible";
  EXPECT_GT(feasible_rows, 10);
}

bool same_log(const RunResult& a, const RunResult& b) {
  if (a.log.size() != b.log.size()) return false;
  for (size_t k = 0; k < a.log.size(); ++k) {
    const LogRow &x = a.log[k], &y = b.log[k];
    if (x.eta != y.eta || x.nu != y.nu || x.tau != y.tau || x.f != y.f || x.v_c != y.v_c ||
        x.eta_m != y.eta_m || x.nu_m != y.nu_m)
      return false;
  }
  return true;
}

// The same seed and run index give the same run bit for bit; another seed or run index another.
TEST(PlantLoop, TheSameSeedGivesTheSameRunBitForBit) {
  const Scenario s = helix_real_plant(10);
  const ControllerConfig& c = *s.find_controller("fdo-ntsmc");
  const RunResult a = simulate(s, c), b = simulate(s, c);
  EXPECT_TRUE(same_log(a, b));
  EXPECT_EQ(a.metrics.IAE, b.metrics.IAE);
  EXPECT_EQ(a.thruster_metrics.thrust_effort, b.thruster_metrics.thrust_effort);

  Scenario other = s;
  other.seed = s.seed + 1;
  const RunResult d = simulate(other, *other.find_controller("fdo-ntsmc"));
  EXPECT_FALSE(same_log(a, d));
  EXPECT_NE(a.metrics.IAE, d.metrics.IAE);
  const RunResult e = simulate(s, c, 1);
  EXPECT_EQ(e.run_index, 1u);
  EXPECT_FALSE(same_log(a, e));
  EXPECT_NE(a.metrics.IAE, e.metrics.IAE);

  // The noise reaches the controller: its measured pose is not the true one.
  double differs = 0;
  for (const LogRow& row : a.log) differs = std::max(differs, (row.eta_m - row.eta).norm());
  EXPECT_GT(differs, 0.01);
}

// Plant sections that ask for nothing (zero current, zero noise, zero delay) change no bit.
TEST(PlantLoop, SectionsThatAskForNothingChangeNothing) {
  const std::string sim =
      "simulation: {horizon: 5, plant_step: 0.001, control_period: 0.01, log_decimation: 1}\n";
  Scenario plain = bluerov2_scenario(sim);
  plain.vehicle.thrusters.clear();
  Scenario empty = bluerov2_scenario(sim,
                                     "environment: {current: {speed: 0}}\n"
                                     "sensors: {pose: {sigma: 0, bias: 0}, velocity: {sigma: 0}}\n"
                                     "actuator: {delay: 0}\n"
                                     "seed: 7\n");
  empty.vehicle.thrusters.clear();
  for (const char* name : {"fdo-ntsmc", "bsmc"}) {
    const RunResult a = simulate(plain, *plain.find_controller(name));
    const RunResult b = simulate(empty, *empty.find_controller(name));
    EXPECT_TRUE(same_log(a, b)) << name;
    EXPECT_EQ(a.metrics.IAE, b.metrics.IAE) << name;
    EXPECT_EQ(a.metrics.control_effort, b.metrics.control_effort) << name;
  }
}

}  // namespace
}  // namespace uuvtrack
