#pragma once
// Checks every geometric reference must pass: its rates are the finite differences of its
// samples.

#include <gtest/gtest.h>

#include <string>

#include "uuvtrack/reference/trajectory.h"

namespace uuvtrack::test {

/// eta_d_dot(t) against the central difference (eta_d(t+h) - eta_d(t-h)) / 2h, and eta_d_ddot
/// against that of eta_d_dot; the error of each is O(h^2) (plus rounding), tolerance `tol`
/// relative to 1 + |value|.
inline void expect_rates_are_finite_differences(const Trajectory& r, double t, double h = 1e-5,
                                                double tol = 1e-6) {
  const ReferenceSample s = r.at(t), plus = r.at(t + h), minus = r.at(t - h);
  const Vec6 velocity = (plus.eta_d - minus.eta_d) / (2 * h);
  const Vec6 acceleration = (plus.eta_d_dot - minus.eta_d_dot) / (2 * h);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(s.eta_d_dot[i], velocity[i], tol * (1 + std::abs(velocity[i])))
        << r.describe() << "\n  DOF " << i << " rate at t = " << t;
    EXPECT_NEAR(s.eta_d_ddot[i], acceleration[i], tol * (1 + std::abs(acceleration[i])))
        << r.describe() << "\n  DOF " << i << " acceleration at t = " << t;
  }
}

}  // namespace uuvtrack::test
