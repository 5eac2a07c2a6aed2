// The plant in waves (docs/waves.md): the water's velocity enters the relative velocity, its
// acceleration the force through added mass and Froude-Krylov; the sea is logged and seeded.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "uuvtrack/environment/waves.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

Scenario waves_scenario() {
  return load_scenario_file(std::string(UUVTRACK_SOURCE_DIR) +
                            "/scenarios/bluerov2/station-keeping-waves.yaml");
}

/// No force at all: the body moves as the sea makes it.
class NoForce : public Controller {
 public:
  void reset() override {}
  Vec6 compute(const TrackingError&) override { return Vec6::Zero(); }
};

/// The scenario's vehicle made a free body: neutrally buoyant (B/g = m) with no restoring
/// moment, added mass a I (no Munk moment), linear damping d I in translation, no thrusters or
/// limits; it
/// starts with the water's velocity at its place.
Scenario free_body(double added_mass, double damping) {
  Scenario s = waves_scenario();
  s.simulation.horizon_s = 12.0;
  s.simulation.log_decimation = 1;
  VehicleParameters& p = s.vehicle;
  p.B = p.W = p.m * 9.81;
  p.r_B = p.r_G = Vec3::Zero();
  p.M_A = added_mass * Mat6::Identity();
  p.D_L.setZero();
  p.D_L.topLeftCorner<3, 3>() = damping * Mat3::Identity();
  p.D_quadratic.setZero();
  p.thrusters.clear();
  p.tau_max.reset();
  s.tau_max.reset();
  const Waves sea(*s.environment.waves, s.seed, 0);
  s.initial.nu.head<3>() = sea.at(0.0, s.initial.eta.head<3>()).velocity;
  return s;
}

RunResult run_free(const Scenario& s) {
  ControllerConfig c = s.controllers.front();
  c.model = s.vehicle;
  return simulate(s, c, std::make_unique<NoForce>());
}

TEST(WavesPlant, ANeutralBodyWithoutDampingMovesWithTheWatersAccelerationWhateverItsAddedMass) {
  for (double added_mass : {0.0, 6.0, 40.0}) {
    const Scenario s = free_body(added_mass, 0.0);
    const RunResult r = run_free(s);
    ASSERT_EQ(r.status, RunStatus::Ok);
    const Waves sea(*s.environment.waves, s.seed, 0);
    double worst = 0, largest = 0;
    for (size_t k = 1; k + 1 < r.log.size(); ++k) {
      const double dt = r.log[k + 1].t - r.log[k - 1].t;
      const Vec3 a = (r.log[k + 1].nu.head<3>() - r.log[k - 1].nu.head<3>()) / dt;
      const Vec3 a_w = sea.at(r.log[k].t, r.log[k].eta.head<3>()).acceleration;
      worst = std::max(worst, (a - a_w).norm());
      largest = std::max(largest, a_w.norm());
      EXPECT_LT(r.log[k].eta.tail<3>().norm(), 1e-9);  // and does not turn
    }
    EXPECT_GT(largest, 0.1) << "a sea that moves";
    EXPECT_LT(worst, 2e-3 * largest) << "added mass " << added_mass;
  }
}

TEST(WavesPlant, AHeavilyDampedBodyMovesWithTheWatersVelocity) {
  // Damping acts on nu_r = nu - nu_w: the body is held to the water's velocity.
  const Scenario s = free_body(0.0, 2000.0);
  const RunResult r = run_free(s);
  ASSERT_EQ(r.status, RunStatus::Ok);
  double worst = 0, largest = 0;
  for (const LogRow& row : r.log) {
    worst = std::max(worst, (row.nu.head<3>() - row.v_w).norm());
    largest = std::max(largest, row.v_w.norm());
  }
  EXPECT_GT(largest, 0.1);
  EXPECT_LT(worst, 0.01 * largest);
}

TEST(WavesPlant, TheLogHasTheSeaAtTheBodyAndASeededRunIsReproducible) {
  Scenario s = waves_scenario();
  s.simulation.horizon_s = 10.0;
  const ControllerConfig& c = *s.find_controller("fdo-ntsmc");
  const RunResult a = simulate(s, c), b = simulate(s, c);
  ASSERT_EQ(a.status, RunStatus::Ok);
  EXPECT_TRUE(a.delta_true_computed);
  const Waves sea(*s.environment.waves, s.seed, 0);
  double e2 = 0;
  for (size_t k = 0; k < a.log.size(); ++k) {
    const LogRow& row = a.log[k];
    const WaveKinematics w = sea.at(row.t, row.eta.head<3>());
    EXPECT_EQ(row.wave_elevation, w.elevation);
    EXPECT_EQ(row.v_w, w.velocity);
    EXPECT_EQ(row.eta, b.log[k].eta);
    e2 += row.eta_e.head<3>().squaredNorm();
  }
  EXPECT_GT(e2, 0.0) << "the sea moves the vehicle off its station";
  // another run index, another sea
  const RunResult other = simulate(s, c, 1);
  EXPECT_NE(other.log.back().wave_elevation, a.log.back().wave_elevation);
}

}  // namespace
}  // namespace uuvtrack
