// Four runs' plant steps in the lanes of one vector (plant_lanes.h): every lane must give the
// bits of VehicleModel::rk4_step for its own vehicle, in both builds (SSE2 and the widest).

#include "simulation/plant_lanes.h"

#include <gtest/gtest.h>

#include <filesystem>

#include <cstring>
#include <random>
#include <stdexcept>

#include "support/test_support.h"
#include "uuvtrack/core/rk4.h"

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

/// A 6-DOF vehicle of full M and D_L (BlueROV2 Heavy, or the test's full vehicle), its constants
/// scaled by factors drawn in [0.8, 1.2].
VehicleParameters varied_full_vehicle(std::mt19937_64& rng, bool bluerov2) {
  std::uniform_real_distribution<double> f(0.8, 1.2);
  VehicleParameters p =
      bluerov2 ? load_vehicle_file(std::filesystem::path(UUVTRACK_SOURCE_DIR) / "vehicles/bluerov2-heavy.yaml")
               : test::full_vehicle();
  p.m *= f(rng);
  p.I_o *= f(rng);
  p.M_A *= f(rng);
  p.D_L *= f(rng);
  for (int i = 0; i < 6; ++i) p.D_quadratic[i] *= f(rng);
  p.W *= f(rng);
  p.B *= f(rng);
  p.r_G = Vec3(0.01 * f(rng), -0.005 * f(rng), 0.02 * f(rng));  // M_RB full
  return p;
}

enum class Vehicles { kPaper, kBlueRov2, kFull };

/// A state of the vehicle's DOF set, a force and three disturbances.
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

using test::same_bits;

/// Four lanes of varied vehicles with random inputs (SSE2 or the widest build).
struct RandomLanes {
  std::vector<VehicleModel> models;
  PlantLanes lanes;
  PlantStepInputs in[kRunLanes];
  RandomLanes(std::mt19937_64& rng, bool widest, double angular_rate,
              Vehicles kind = Vehicles::kPaper) {
    lanes.use_widest(widest);
    for (int l = 0; l < kRunLanes; ++l) {
      models.emplace_back(kind == Vehicles::kPaper
                              ? varied_paper_vehicle(rng)
                              : varied_full_vehicle(rng, kind == Vehicles::kBlueRov2));
      lanes.set_vehicle(l, models.back());
      in[l] = random_inputs(rng, models.back().dofs().mask(), angular_rate);
    }
  }
};

/// Lane l's plant step as VehicleModel::rk4_step takes it alone.
Vec12 plant_step_alone(const VehicleModel& model, const PlantStepInputs& in, double h) {
  return model.rk4_step(in.attitude, in.x, in.tau, in.delta_start, in.delta_mid, in.delta_end, h);
}

void expect_lanes_match(bool widest, double h, double angular_rate, bool hold_attitude,
                        Vehicles kind = Vehicles::kPaper) {
  std::mt19937_64 rng(widest ? 11 : 12);
  for (int trial = 0; trial < 300; ++trial) {
    RandomLanes r(rng, widest, angular_rate, kind);
    const std::vector<VehicleModel>& models = r.models;
    auto& in = r.in;
    if (hold_attitude) {  // lane 1 without angular rates: its stages do not turn at all
      in[1].x[9] = 0.0;
      in[1].x[10] = 0.0;
      in[1].x[11] = 0.0;
    }
    Vec12 out[kRunLanes];
    r.lanes.rk4_step(in, h, out);
    for (int l = 0; l < kRunLanes; ++l) {
      const Vec12 alone = plant_step_alone(models[static_cast<size_t>(l)], in[l], h);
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

TEST(PlantLanes, EveryLaneGivesItsRunsBitsForSixDofVehiclesOfFullM) {
  // BlueROV2 Heavy and a vehicle with every term of Fossen's model (full M_A and D_L, r_G off
  // the origin, roll free), in both builds, at ordinary and at far-turning steps.
  for (const Vehicles kind : {Vehicles::kBlueRov2, Vehicles::kFull}) {
    expect_lanes_match(false, 1e-3, 0.5, false, kind);
    expect_lanes_match(true, 1e-3, 0.5, false, kind);
    expect_lanes_match(true, 0.05, 1.0, true, kind);
  }
}

TEST(PlantLanes, LanesWhoseStagesDoNotTurnOrTurnFarGiveTheirBitsToo) {
  // h = 0.05 s at rates up to 1 rad/s turns some stages by more than 0.01 rad (sin and cos
  // anew); a lane without pitch and yaw rates does not turn at all.
  expect_lanes_match(false, 0.05, 1.0, true);
  expect_lanes_match(true, 0.05, 1.0, true);
}

/// One RK4 step of the Eq. 11 reference as the simulation takes it (vehicle_rhs.h's
/// eq11_reference_step): tau_d at the start, middle and end, no delta, the stages' attitudes
/// turned from the start's.
Vec12 reference_step_alone(const VehicleModel& model, const PlantStepInputs& in, double h) {
  const Vec6 eta_start = in.x.head<6>();
  const auto rhs = [&](const Vec12& x, const Vec6& tau) {
    return model.state_derivative(Attitude(in.attitude, eta_start, x.head<6>()), x.tail<6>(), tau,
                                  Vec6::Zero());
  };
  return rk4_step_with_input(rhs, in.x, h, in.tau, in.tau_mid, in.tau_end);
}

TEST(PlantLanes, LanesStepReferencesWhoseForceVariesBesidePlants) {
  // Lanes 1 and 2 step Eq. 11 references (tau varies, deltas zero), lanes 0 and 3 plants: each
  // gets its own bits, in both builds.
  for (const bool widest : {false, true}) {
    std::mt19937_64 rng(widest ? 21 : 22);
    for (int trial = 0; trial < 300; ++trial) {
      RandomLanes r(rng, widest, 0.5);
      const std::vector<VehicleModel>& models = r.models;
      const PlantLanes& lanes = r.lanes;
      auto& in = r.in;
      for (int l : {1, 2}) {
        in[l].tau_varies = true;
        in[l].tau_mid = 1.3 * in[l].tau + Vec6::Constant(0.25).cwiseProduct(in[l].tau.cwiseSign());
        in[l].tau_end = 0.7 * in[l].tau;
        in[l].delta_start = in[l].delta_mid = in[l].delta_end = Vec6::Zero();
      }
      Vec12 out[kRunLanes];
      lanes.rk4_step(in, 1e-3, out);
      for (int l = 0; l < kRunLanes; ++l) {
        const VehicleModel& m = models[static_cast<size_t>(l)];
        const Vec12 alone = in[l].tau_varies ? reference_step_alone(m, in[l], 1e-3)
                                             : plant_step_alone(m, in[l], 1e-3);
        ASSERT_TRUE(same_bits(out[l], alone))
            << (widest ? "widest" : "sse2") << ", trial " << trial << ", lane " << l
            << "\nlanes: " << out[l].transpose() << "\nalone: " << alone.transpose();
      }
      // The varying force is used: holding it changes the reference lanes' steps.
      PlantStepInputs held[kRunLanes] = {in[0], in[1], in[2], in[3]};
      held[1].tau_varies = false;
      Vec12 out_held[kRunLanes];
      lanes.rk4_step(held, 1e-3, out_held);
      ASSERT_FALSE(same_bits(out_held[1], out[1]));
      ASSERT_TRUE(same_bits(out_held[2], out[2]));
    }
  }
}

TEST(PlantLanes, TheLanesAreIndependent) {
  // Changing one lane's vehicle and state leaves the other lanes' results as they were.
  std::mt19937_64 rng(5);
  RandomLanes r(rng, true, 0.5);
  PlantLanes& lanes = r.lanes;
  auto& in = r.in;
  Vec12 before[kRunLanes], after[kRunLanes];
  lanes.rk4_step(in, 1e-3, before);
  const VehicleModel other(varied_paper_vehicle(rng));
  lanes.set_vehicle(2, other);
  in[2] = random_inputs(rng, other.dofs().mask(), 0.5);
  lanes.rk4_step(in, 1e-3, after);
  for (int l : {0, 1, 3}) EXPECT_TRUE(same_bits(before[l], after[l])) << "lane " << l;
  EXPECT_FALSE(same_bits(before[2], after[2]));
}

TEST(PlantLanes, RefusesAVehicleOfAnotherShapeThanTheOtherLanes) {
  const VehicleModel paper(test::paper_vehicle()), full(test::full_vehicle());
  EXPECT_TRUE(PlantLanes::can_share({&paper, &paper}));
  EXPECT_TRUE(PlantLanes::can_share({&full, &full}));
  EXPECT_FALSE(PlantLanes::can_share({&paper, &full}));  // diagonal and roll held, or neither
  EXPECT_FALSE(PlantLanes::can_share({}));
  PlantLanes lanes;
  EXPECT_NO_THROW(lanes.set_vehicle(0, full));
  EXPECT_THROW(lanes.set_vehicle(1, paper), std::invalid_argument);
  EXPECT_THROW(lanes.set_vehicle(kRunLanes, full), std::invalid_argument);
  EXPECT_NO_THROW(lanes.set_vehicle(1, full));
}

}  // namespace
}  // namespace uuvtrack
