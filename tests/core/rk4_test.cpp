// RK4 is fourth order: halving the step divides the global error by about 16.

#include "uuvtrack/core/rk4.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

namespace uuvtrack {
namespace {

using Vec2 = Eigen::Vector2d;

/// The harmonic oscillator x' = y, y' = -x: smooth, with the closed form x = sin(t) + cos(t).
Vec2 oscillator(double, const Vec2& s) { return Vec2(s[1], -s[0]); }

double error_at_10s(double h) {
  Vec2 s(1.0, 1.0);  // x(0) = 1, x'(0) = 1
  const int n = static_cast<int>(std::lround(10.0 / h));
  for (int k = 0; k < n; ++k) s = rk4_step(oscillator, k * h, s, h);
  const Vec2 exact(std::sin(10.0) + std::cos(10.0), std::cos(10.0) - std::sin(10.0));
  return (s - exact).norm();
}

TEST(Rk4, HalvingTheStepDividesTheErrorBySixteen) {
  const double e1 = error_at_10s(0.05), e2 = error_at_10s(0.025), e3 = error_at_10s(0.0125);
  EXPECT_NEAR(e1 / e2, 16.0, 1.0);
  EXPECT_NEAR(e2 / e3, 16.0, 1.0);
}

/// Time-dependent right-hand side x' = t^3: RK4 is exact for polynomials up to degree 3.
TEST(Rk4, IsExactForACubicInTime) {
  Eigen::Matrix<double, 1, 1> x;
  x << 0.0;
  const auto f = [](double t, const Eigen::Matrix<double, 1, 1>&) {
    return Eigen::Matrix<double, 1, 1>(t * t * t);
  };
  for (int k = 0; k < 10; ++k) x = rk4_step(f, 0.3 * k, x, 0.3);
  EXPECT_NEAR(x[0], std::pow(3.0, 4) / 4.0, 1e-12);
}

TEST(Rk4, StagedInputVersionMatchesTheTimeVersion) {
  using V = Eigen::Matrix<double, 1, 1>;
  const auto u = [](double t) { return V(std::cos(3 * t)); };
  const auto f_time = [&](double t, const V& x) { return V(-x[0] + u(t)[0]); };
  const auto f_input = [](const V& x, const V& ut) { return V(-x[0] + ut[0]); };
  V a(1.0), b(1.0);
  const double h = 0.01;
  for (int k = 0; k < 100; ++k) {
    const double t = k * h;
    a = rk4_step(f_time, t, a, h);
    b = rk4_step_with_input(f_input, b, h, u(t), u(t + h / 2), u(t + h));
  }
  EXPECT_NEAR(a[0], b[0], 1e-15);
}

}  // namespace
}  // namespace uuvtrack
