// Four runs' tracking errors computed together (tracking_error_lanes.h) must be, lane by lane,
// the bits of set_tracking_error, in both builds, angles that wrap included.

#include "simulation/tracking_error_lanes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "uuvtrack/paper/builtin.h"
#include "support/test_support.h"

namespace uuvtrack {
namespace {

using test::same_bits;

TEST(TrackingErrorLanes, EachLaneGetsItsOwnTrackingErrorBits) {
  const Scenario paper = builtin_paper_scenario(1);
  const DofSet dofs = paper.vehicle.dofs;
  for (bool widest : {false, true}) {
    std::mt19937_64 rng(widest ? 31 : 32);
    std::uniform_real_distribution<double> f(0.8, 1.2), pose(-2.0, 2.0), angle(-3.1, 3.1),
        rate(-0.5, 0.5);
    std::vector<VehicleModel> models;
    for (int l = 0; l < kRunLanes; ++l) {
      VehicleParameters v = paper.vehicle;
      v.m *= f(rng);
      for (int i = 0; i < 6; ++i) v.D_L(i, i) *= f(rng);
      models.emplace_back(v);
    }
    TrackingErrorLanes lanes;
    lanes.use_widest(widest);
    for (int l = 0; l < kRunLanes; ++l) lanes.set_model(l, models[static_cast<size_t>(l)]);
    int wrapped = 0;
    for (int draw = 0; draw < 500; ++draw) {
      ControlPeriod p[kRunLanes];
      TrackingError own[kRunLanes];
      const bool active[kRunLanes] = {true, draw % 3 != 0, true, draw % 2 == 0};
      for (int l = 0; l < kRunLanes; ++l) {
        Vec6 eta, nu;
        ReferenceSample ref;
        for (int i = 0; i < 6; ++i) {
          const bool angle_dof = is_angle(i);
          eta[i] = angle_dof ? angle(rng) : pose(rng);
          nu[i] = rate(rng);
          ref.eta_d[i] = angle_dof ? angle(rng) : pose(rng);
          ref.eta_d_dot[i] = rate(rng);
          ref.eta_d_ddot[i] = rate(rng);
        }
        const Vec6 mask = dofs.mask();
        eta = eta.cwiseProduct(mask), nu = nu.cwiseProduct(mask);
        ref.eta_d = ref.eta_d.cwiseProduct(mask);
        wrapped += std::abs(eta[kPsi] - ref.eta_d[kPsi]) > kPi;
        const VehicleModel& m = models[static_cast<size_t>(l)];
        set_tracking_error_inputs(p[l].e, m, 0.1 * draw, eta, Attitude(eta), nu, ref);
        set_tracking_error(own[l], m, 0.1 * draw, eta, Attitude(eta), nu, ref);
      }
      const ControlPeriod before = p[1];
      lanes.compute(p, active);
      for (int l = 0; l < kRunLanes; ++l) {
        if (!active[l]) continue;
        ASSERT_TRUE(same_bits(p[l].e.eta_e, own[l].eta_e)) << "draw " << draw << " lane " << l;
        ASSERT_TRUE(same_bits(p[l].e.omega_e, own[l].omega_e)) << "draw " << draw;
        ASSERT_TRUE(same_bits(p[l].e.Theta_e, own[l].Theta_e)) << "draw " << draw;
      }
      if (!active[1]) {
        EXPECT_TRUE(same_bits(p[1].e.Theta_e, before.e.Theta_e));  // a lane left out: untouched
      }
    }
    EXPECT_GT(wrapped, 50);  // the case tests the wrap it says it does
  }
}

TEST(TrackingErrorLanes, OnlyModelsOfOneShapeShareLanes) {
  const Scenario paper = builtin_paper_scenario(1);
  VehicleParameters off_centre = paper.vehicle;
  off_centre.r_G = Vec3(0.0, 0.0, 0.02);
  const VehicleModel a(paper.vehicle), b(off_centre);
  EXPECT_TRUE(TrackingErrorLanes::can_share({&a, &a}));
  EXPECT_FALSE(TrackingErrorLanes::can_share({&a, &b}));
  EXPECT_TRUE(TrackingErrorLanes::can_share({&b, &b}));  // M_RB full: any vehicle
  EXPECT_FALSE(TrackingErrorLanes::can_share({}));
  TrackingErrorLanes lanes;
  EXPECT_NO_THROW(lanes.set_model(0, b));
  EXPECT_THROW(lanes.set_model(1, a), std::invalid_argument);
}

}  // namespace
}  // namespace uuvtrack
