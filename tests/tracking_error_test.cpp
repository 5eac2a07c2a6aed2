// Eq. 15 holds: finite differences of a simulated omega_e match its right-hand side
// J(eta) M^-1 tau + delta + Theta_e (with J(eta), not the paper's misprinted J(eta_e)).

#include "uuvtrack/tracking_error.h"

#include <gtest/gtest.h>

#include "test_support.h"
#include "uuvtrack/rk4.h"

namespace uuvtrack {
namespace {

TEST(TrackingError, FiniteDifferencesOfOmegaEMatchEq15) {
  const Scenario s = builtin_paper_scenario(1);
  const VehicleModel model(s.vehicle);
  const Vec5 tau = (Vec5() << 80, -40, 30, 6, -9).finished();  // held, N and N m
  const auto plant = [&](double t, const Vec10& x) {
    Vec10 dx;
    dx << J_times(x.head<5>(), x.tail<5>()),
        model.nu_dot(x.head<5>(), x.tail<5>(), tau, s.disturbance(t));
    return dx;
  };
  const auto reference = [&](double t, const Vec10& x) {
    Vec10 dx;
    dx << J_times(x.head<5>(), x.tail<5>()),
        model.nu_dot(x.head<5>(), x.tail<5>(), s.tau_d(t), Vec5::Zero());
    return dx;
  };
  const auto omega_e = [&](const Vec10& x, const Vec10& xd) {
    return tracking_error(model, x.head<5>(), x.tail<5>(), xd.head<5>(), xd.tail<5>(), Vec5::Zero())
        .omega_e;
  };
  Vec10 x, xd;
  x << 15.2, 7.1, 2.8, 0.3, -0.6, 0.5, -0.2, 0.1, 0.08, -0.15;
  xd << 15.0, 7.3, 3.0, -0.1, 0.4, 0.45, 0.05, -0.04, -0.02, 0.12;
  for (const double t : {0.0, 3.3, 17.0}) {
    const double h = 1e-4;
    const Vec5 numeric = (omega_e(rk4_step(plant, t, x, h), rk4_step(reference, t, xd, h)) -
                          omega_e(rk4_step(plant, t, x, -h), rk4_step(reference, t, xd, -h))) /
                         (2 * h);
    const TrackingError e =
        tracking_error(model, x.head<5>(), x.tail<5>(), xd.head<5>(), xd.tail<5>(), s.tau_d(t));
    const Vec5 analytic = omega_e_dot(e, tau, s.disturbance(t));
    EXPECT_LT((numeric - analytic).cwiseAbs().maxCoeff(), 1e-6)
        << "t = " << t << "\nnumeric " << numeric.transpose() << "\nanalytic "
        << analytic.transpose();
  }
}

TEST(TrackingError, ForceForInvertsAccelerationOf) {
  const VehicleModel model(test::paper_vehicle());
  const Vec5 eta = (Vec5() << 1, 2, 3, 0.4, -1.1).finished();
  const TrackingError e = tracking_error(model, eta, Vec5::Zero(), eta, Vec5::Zero(), Vec5::Zero());
  const Vec5 a = (Vec5() << 0.1, -0.2, 0.3, -0.4, 0.5).finished();
  EXPECT_LT((e.acceleration_of(e.force_for(a)) - a).norm(), 1e-13);
}

}  // namespace
}  // namespace uuvtrack
