// The error system: Eq. 15 holds (finite differences of a simulated omega_e match its right-hand
// side J(eta) M^-1 tau + delta + Theta_e, with J(eta), not the paper's misprinted J(eta_e)), in 5
// and in 6 DOF; angle errors are wrapped to (-pi, pi].

#include "uuvtrack/control/tracking_error.h"

#include <gtest/gtest.h>

#include "support/test_support.h"
#include "uuvtrack/core/rk4.h"

namespace uuvtrack {
namespace {

/// [eta_dot; nu_dot] of `model` with tau held and disturbance delta(t).
template <typename Delta>
auto motion(const VehicleModel& model, const Vec6& tau, Delta delta) {
  return [&model, tau, delta](double t, const Vec12& x) {
    Vec12 dx;
    const Vec6 eta = x.head<6>(), nu = x.tail<6>();
    dx << model.J_times(Attitude(eta), nu), model.nu_dot(eta, nu, tau, delta(t));
    return dx;
  };
}

/// Eq. 15 by finite differences, for the plant `model` against an Eq. 11 reference of the same
/// model driven by a constant tau_d.
void check_eq15(const VehicleModel& model, const Vec12& x, const Vec12& xd, const Vec6& tau,
                const Vec6& tau_d) {
  const Vec6 mask = model.dofs().mask();
  const auto delta = [&](double t) {
    return Vec6((Vec6() << 0.3 * std::cos(0.6 * t), 0.4 * std::sin(t), -0.2, 0.1, 0.05 * t, -0.1)
                    .finished()
                    .cwiseProduct(mask));
  };
  const auto plant = motion(model, tau, delta);
  const auto reference = motion(model, tau_d, [](double) { return Vec6::Zero().eval(); });
  const auto omega_e = [&](const Vec12& s, const Vec12& sd) {
    const Vec6 eta_d = sd.head<6>();
    return tracking_error(
               model, 0.0, s.head<6>(), s.tail<6>(),
               model_reference_sample(model, eta_d, Attitude(eta_d), sd.tail<6>(), tau_d))
        .omega_e;
  };
  for (const double t : {0.0, 3.3, 17.0}) {
    const double h = 1e-4;
    const Vec6 numeric = (omega_e(rk4_step(plant, t, x, h), rk4_step(reference, t, xd, h)) -
                          omega_e(rk4_step(plant, t, x, -h), rk4_step(reference, t, xd, -h))) /
                         (2 * h);
    const Vec6 eta_d = xd.head<6>();
    const TrackingError e =
        tracking_error(model, t, x.head<6>(), x.tail<6>(),
                       model_reference_sample(model, eta_d, Attitude(eta_d), xd.tail<6>(), tau_d));
    const Vec6 analytic = omega_e_dot(e, tau, delta(t));
    EXPECT_LT((numeric - analytic).cwiseAbs().maxCoeff(), 1e-6)
        << "t = " << t << "\nnumeric " << numeric.transpose() << "\nanalytic "
        << analytic.transpose();
  }
}

TEST(TrackingError, FiniteDifferencesOfOmegaEMatchEq15InThePaperDofSet) {
  const VehicleModel model(test::paper_vehicle());
  Vec12 x, xd;
  x << 15.2, 7.1, 2.8, 0, 0.3, -0.6, 0.5, -0.2, 0.1, 0, 0.08, -0.15;
  xd << 15.0, 7.3, 3.0, 0, -0.1, 0.4, 0.45, 0.05, -0.04, 0, -0.02, 0.12;
  check_eq15(model, x, xd, (Vec6() << 80, -40, 30, 0, 6, -9).finished(),
             (Vec6() << 50, 20, 10, 0, -5, 5).finished());
}

TEST(TrackingError, FiniteDifferencesOfOmegaEMatchEq15In6DofWithAFullMassMatrix) {
  const VehicleModel model(test::full_vehicle());
  Vec12 x, xd;
  x << 1.2, 0.1, 2.8, 0.2, 0.3, -0.6, 0.5, -0.2, 0.1, 0.1, 0.08, -0.15;
  xd << 1.0, 0.3, 3.0, -0.1, -0.1, 0.4, 0.45, 0.05, -0.04, -0.05, -0.02, 0.12;
  check_eq15(model, x, xd, (Vec6() << 20, -10, 5, 1, 2, -3).finished(),
             (Vec6() << 5, 2, 1, 0.3, -0.5, 0.5).finished());
}

TEST(TrackingError, ForceForInvertsAccelerationOfWithAFullMassMatrix) {
  const VehicleModel model(test::full_vehicle());
  const Vec6 eta = (Vec6() << 1, 2, 3, 0.2, 0.4, -1.1).finished();
  const TrackingError e = tracking_error(model, 0.0, eta, Vec6::Zero(), ReferenceSample{eta});
  const Vec6 a = (Vec6() << 0.1, -0.2, 0.3, 0.05, -0.4, 0.5).finished();
  EXPECT_LT((e.acceleration_of(e.force_for(a)) - a).norm(), 1e-13);
}

TEST(TrackingError, HeadingErrorIsWrappedAcrossPlusMinusPi) {
  // A heading of +3.1 rad against a desired -3.13 rad is 0.0532 rad off, not 6.23.
  const VehicleModel model(test::paper_vehicle());
  Vec6 eta = Vec6::Zero(), eta_d = Vec6::Zero();
  eta[kPsi] = 3.1;
  eta_d[kPsi] = -3.13;
  const TrackingError e = tracking_error(model, 0.0, eta, Vec6::Zero(), ReferenceSample{eta_d});
  EXPECT_NEAR(e.eta_e[kPsi], 3.1 + 3.13 - 2 * kPi, 1e-15);
  EXPECT_LT(std::abs(e.eta_e[kPsi]), 0.06);
  // and the other way round, and exactly pi stays pi (the interval is (-pi, pi])
  EXPECT_NEAR(pose_error(eta_d, eta)[kPsi], -(3.1 + 3.13 - 2 * kPi), 1e-15);
  EXPECT_EQ(wrap_to_pi(kPi), kPi);
  EXPECT_NEAR(wrap_to_pi(-kPi), kPi, 1e-15);
  EXPECT_NEAR(wrap_to_pi(7.0), 7.0 - 2 * kPi, 1e-15);
  EXPECT_EQ(wrap_to_pi(0.3), 0.3);  // bit for bit inside
  // positions are not wrapped
  eta[kX] = 10;
  EXPECT_EQ(pose_error(eta, eta_d)[kX], 10.0);
}

}  // namespace
}  // namespace uuvtrack
