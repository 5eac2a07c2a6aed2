// Four runs' plant steps in the lanes of one vector (plant_lanes.h): every lane must give the
// bits of VehicleModel::rk4_step for its own vehicle, in both builds (SSE2 and the widest).

#include "uuvtrack/plant_lanes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <stdexcept>

#include "test_support.h"

namespace uuvtrack {
namespace {

/// The paper's vehicle with its constants scaled by factors drawn in [0.8, 1.2].
VehicleParameters varied_paper_vehicle(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> f(0.8, 1.2);
  VehicleParameters p = test::paper_vehicle();
  p.m *= f(rng);
  p.I_o *= f(rng);
  for (int i = 0; i < 6; ++i) {
    p.M_A(i, i) *= f(rng);
    p.D_L(i, i) *= f(rng);
    p.D_quadratic[i] *= f(rng);
  }
  p.W *= f(rng);
  p.B *= f(rng);
  p.r_B = Vec3(0.01 * f(rng), 0.0, -0.02 * f(rng));  // restoring moments; M stays diagonal
  return p;
}

/// A state of the paper's DOF set (roll and its rate 0), a force and three disturbances.
PlantStepInputs random_inputs(std::mt19937_64& rng, const Vec6& mask, double angular_rate) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PlantStepInputs s;
  Vec6 eta, nu;
  for (int i = 0; i < 6; ++i) {
    eta[i] = (i < 3 ? 20.0 : 1.2) * u(rng);
    nu[i] = (i < 3 ? 2.0 : angular_rate) * u(rng);
    s.tau[i] = 50.0 * u(rng) * mask[i];
    s.delta_start[i] = 0.5 * u(rng) * mask[i];
    s.delta_mid[i] = 0.5 * u(rng) * mask[i];
    s.delta_end[i] = 0.5 * u(rng) * mask[i];
  }
  eta = eta.cwiseProduct(mask);
  nu = nu.cwiseProduct(mask);
  s.x << eta, nu;
  s.attitude = Attitude(eta);
  return s;
}

bool same_bits(const Vec12& a, const Vec12& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 12) == 0;
}

void expect_lanes_match(bool widest, double h, double angular_rate, bool hold_attitude) {
  std::mt19937_64 rng(widest ? 11 : 12);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<VehicleModel> models;
    PlantLanes lanes;
    lanes.use_widest(widest);
    PlantStepInputs in[kRunLanes];
    for (int l = 0; l < kRunLanes; ++l) {
      models.emplace_back(varied_paper_vehicle(rng));
      lanes.set_vehicle(l, models.back());
      in[l] = random_inputs(rng, models.back().dofs().mask(), angular_rate);
      if (hold_attitude && l == 1) {  // no pitch or yaw rate: the stages do not turn at all
        in[l].x[10] = 0.0;
        in[l].x[11] = 0.0;
      }
    }
    Vec12 out[kRunLanes];
    lanes.rk4_step(in, h, out);
    for (int l = 0; l < kRunLanes; ++l) {
      const Vec12 alone = models[static_cast<size_t>(l)].rk4_step(
          in[l].attitude, in[l].x, in[l].tau, in[l].delta_start, in[l].delta_mid, in[l].delta_end,
          h);
      ASSERT_TRUE(same_bits(out[l], alone))
          << "trial " << trial << ", lane " << l << "\nlanes: " << out[l].transpose()
          << "\nalone: " << alone.transpose();
      ASSERT_NE(out[l], in[l].x);  // the step moved the state
    }
  }
}

TEST(PlantLanes, EveryLaneGivesItsRunsBitsWithSse2) { expect_lanes_match(false, 1e-3, 0.5, false); }

TEST(PlantLanes, EveryLaneGivesItsRunsBitsWithTheWidestBuild) {
  expect_lanes_match(true, 1e-3, 0.5, false);
}

TEST(PlantLanes, LanesWhoseStagesDoNotTurnOrTurnFarGiveTheirBitsToo) {
  // h = 0.05 s at rates up to 1 rad/s turns some stages by more than 0.01 rad (sin and cos
  // anew); a lane without pitch and yaw rates does not turn at all.
  expect_lanes_match(false, 0.05, 1.0, true);
  expect_lanes_match(true, 0.05, 1.0, true);
}

TEST(PlantLanes, TheLanesAreIndependent) {
  // Changing one lane's vehicle and state leaves the other lanes' results as they were.
  std::mt19937_64 rng(5);
  std::vector<VehicleModel> models;
  PlantLanes lanes;
  PlantStepInputs in[kRunLanes];
  for (int l = 0; l < kRunLanes; ++l) {
    models.emplace_back(varied_paper_vehicle(rng));
    lanes.set_vehicle(l, models.back());
    in[l] = random_inputs(rng, models.back().dofs().mask(), 0.5);
  }
  Vec12 before[kRunLanes], after[kRunLanes];
  lanes.rk4_step(in, 1e-3, before);
  const VehicleModel other(varied_paper_vehicle(rng));
  lanes.set_vehicle(2, other);
  in[2] = random_inputs(rng, other.dofs().mask(), 0.5);
  lanes.rk4_step(in, 1e-3, after);
  for (int l : {0, 1, 3}) EXPECT_TRUE(same_bits(before[l], after[l])) << "lane " << l;
  EXPECT_FALSE(same_bits(before[2], after[2]));
}

TEST(PlantLanes, RefusesAVehicleOutsideThePapersKind) {
  PlantLanes lanes;
  EXPECT_THROW(lanes.set_vehicle(0, VehicleModel(test::full_vehicle())), std::invalid_argument);
  EXPECT_THROW(lanes.set_vehicle(kRunLanes, VehicleModel(test::paper_vehicle())),
               std::invalid_argument);
  EXPECT_NO_THROW(lanes.set_vehicle(0, VehicleModel(test::paper_vehicle())));
}

}  // namespace
}  // namespace uuvtrack
