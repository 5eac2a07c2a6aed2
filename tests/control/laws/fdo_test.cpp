// The finite-time disturbance observer (Eqs. 17-18) recovers a known delta(t).

#include "uuvtrack/control/laws/fdo.h"

#include <gtest/gtest.h>

#include <numbers>

#include "support/test_support.h"
#include "uuvtrack/simulation/simulation.h"

namespace uuvtrack {
namespace {

constexpr double pi = std::numbers::pi;

/// Open loop on the error system with no input: omega_e_dot = delta, delta the paper's
/// x-row 0.3 cos(0.2 pi t - pi/3), so omega_e is known in closed form.
TEST(Fdo, RecoversThePapersDisturbanceOnAKnownSignal) {
  const double a = 0.3, w = 0.2 * pi, phi = -pi / 3;
  const auto omega = [&](double t) {
    return Vec6::Constant(a / w * (std::sin(w * t + phi) - std::sin(phi)));
  };
  const auto delta = [&](double t) { return Vec6::Constant(a * std::cos(w * t + phi)); };
  FiniteTimeDisturbanceObserver fdo(FdoGains{});  // the paper's gains
  fdo.reset(omega(0.0));
  const double dt = 1e-3;
  double worst_after_2s = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * dt;
    if (t >= 2.0)
      worst_after_2s = std::max(worst_after_2s, (fdo.z1() - delta(t)).cwiseAbs().maxCoeff());
    fdo.update(omega(t), Vec6::Zero(), dt);
  }
  EXPECT_LT(worst_after_2s, 2e-3) << "max |z1 - delta| for t >= 2 s (amplitude 0.3)";
}

/// Closed loop, the paper's condition 1: z1 follows all five rows of delta after 2 s.
TEST(Fdo, FollowsDeltaInsideFdoNtsmcOnCondition1) {
  const Scenario s = builtin_paper_scenario(1);
  const RunResult r = simulate(s, *s.find_controller("fdo-ntsmc"));
  ASSERT_EQ(r.status, RunStatus::Ok);
  double worst = 0;
  for (const LogRow& row : r.log)
    if (row.t >= 2.0) worst = std::max(worst, (row.z1 - row.delta).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 5e-3) << "max |z1 - delta| over t >= 2 s, all DOF (amplitudes 0.2-0.6)";
  ASSERT_TRUE(r.metrics.fdo_rms_error.has_value());
  EXPECT_LT(r.metrics.fdo_rms_error->maxCoeff(), 0.05);  // includes the first-second transient
}

}  // namespace
}  // namespace uuvtrack
