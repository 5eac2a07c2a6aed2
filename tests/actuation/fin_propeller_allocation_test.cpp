// The torpedo AUV's allocation (fin_propeller_allocation.h) on REMUS 100's fins and propeller:
// its inverse (the force of the allocated commands is the demanded [X, M, N] when nothing
// saturates), the clamping and its flags, the fins' low-speed limit, held commands.

#include "uuvtrack/actuation/fin_propeller_allocation.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/model/auv_plant.h"

namespace uuvtrack {
namespace {

const AuvPlant& remus() {
  static const AuvPlant plant(
      load_vehicle_file(std::string(UUVTRACK_SOURCE_DIR) + "/vehicles/remus100.yaml"));
  return plant;
}

FinPropellerAllocation allocation(double min_fin_speed = 0.3) {
  return FinPropellerAllocation(remus().fins(), &remus().propeller(), min_fin_speed);
}

constexpr DofSet kSurgePitchYaw = DofSet::from_bits(0b110001);

TEST(FinPropellerAllocation, EachFinTurnsAboutItsMoment) {
  const FinPropellerAllocation a = allocation();
  EXPECT_EQ(a.fin_dof(0), kPsi);    // rudder (hinged about z): yaw
  EXPECT_EQ(a.fin_dof(1), kTheta);  // stern plane (about y): pitch
}

// The inverse: random speeds 0.5-2.5 m/s and sway/heave, demands inside the limits; the force
// of the allocated commands at that velocity is the demand in X, M and N.
TEST(FinPropellerAllocation, TheAllocatedCommandsGiveTheDemandedForce) {
  const FinPropellerAllocation a = allocation();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    Vec6 nu = Vec6::Zero();
    nu[0] = 1.5 + unit(rng);
    nu[1] = 0.1 * unit(rng), nu[2] = 0.1 * unit(rng), nu[5] = 0.05 * unit(rng);
    Vec6 tau = Vec6::Zero();
    tau[kX] = 20 + 15 * unit(rng);
    tau[kTheta] = 2 * unit(rng);
    tau[kPsi] = 2 * unit(rng);
    const AuvAllocation r = a.allocate(tau, nu, kSurgePitchYaw, AuvCommands::Zero(3));
    if (r.fin_saturated || r.propeller_saturated) continue;
    ++checked;
    ASSERT_TRUE(r.fins_effective);
    const Vec6 f = a.force(r.commands, nu);
    for (int dof : {kX, kTheta, kPsi})
      EXPECT_NEAR(f[dof], tau[dof], 1e-9 * (1 + std::abs(tau[dof]))) << k << " dof " << dof;
    EXPECT_EQ(r.achieved, f);
    // The plant sees the same force (no current: nu_r = nu).
    const Vec6 plant = remus().actuator_force(nu, nu, r.commands);
    for (int dof : {kX, kTheta, kPsi}) EXPECT_NEAR(plant[dof], tau[dof], 1e-9 * (1 + std::abs(tau[dof])));
  }
  EXPECT_GT(checked, 100);
}

TEST(FinPropellerAllocation, ClampsAtTheLimitsAndSaysSo) {
  const FinPropellerAllocation a = allocation();
  Vec6 nu = Vec6::Zero();
  nu[0] = 1.5;
  Vec6 tau = Vec6::Zero();
  tau[kPsi] = 1e4;  // far beyond the rudder at 1.5 m/s
  tau[kX] = 1e4;    // far beyond 1525 rpm
  const AuvAllocation r = a.allocate(tau, nu, kSurgePitchYaw, AuvCommands::Zero(3));
  EXPECT_TRUE(r.fin_saturated);
  EXPECT_TRUE(r.propeller_saturated);
  EXPECT_DOUBLE_EQ(std::abs(r.commands[0]), remus().fins()[0].params().max_deflection);
  EXPECT_EQ(r.commands[1], 0);  // no pitch demanded
  EXPECT_DOUBLE_EQ(r.commands[2], 1525);
  const AuvAllocation quiet = a.allocate(Vec6::Zero(), nu, kSurgePitchYaw, AuvCommands::Zero(3));
  EXPECT_FALSE(quiet.fin_saturated);
  EXPECT_FALSE(quiet.propeller_saturated);
}

TEST(FinPropellerAllocation, BelowTheMinimumSpeedTheFinsAreHeldAtZero) {
  const FinPropellerAllocation a = allocation(0.3);
  Vec6 nu = Vec6::Zero();
  nu[0] = 0.2;
  Vec6 tau = Vec6::Zero();
  tau[kTheta] = 1, tau[kPsi] = 1, tau[kX] = 5;
  const AuvAllocation r = a.allocate(tau, nu, kSurgePitchYaw, AuvCommands::Zero(3));
  EXPECT_FALSE(r.fins_effective);
  EXPECT_EQ(r.commands[0], 0);
  EXPECT_EQ(r.commands[1], 0);
  EXPECT_NEAR(a.force(r.commands, nu)[kX], 5, 1e-9);  // the propeller still acts
  nu[0] = 0.31;
  EXPECT_TRUE(a.allocate(tau, nu, kSurgePitchYaw, AuvCommands::Zero(3)).fins_effective);
}

TEST(FinPropellerAllocation, DofsOutsideTheSetKeepTheHeldCommands) {
  const FinPropellerAllocation a = allocation();
  Vec6 nu = Vec6::Zero();
  nu[0] = 1.5;
  Vec6 tau = Vec6::Zero();
  tau[kX] = 50, tau[kTheta] = 2, tau[kPsi] = 2;
  AuvCommands held(3);
  held << 0.01, 0.02, 900;
  const AuvAllocation r = a.allocate(tau, nu, DofSet::from_bits(1u << kPsi), held);
  EXPECT_NE(r.commands[0], 0.01);  // the rudder is allocated
  EXPECT_EQ(r.commands[1], 0.02);
  EXPECT_EQ(r.commands[2], 900);
}

TEST(FinPropellerAllocation, ANegativeMinimumSpeedIsRefused) {
  EXPECT_THROW(allocation(-1), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
