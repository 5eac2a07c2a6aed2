// Wave spectra (m0 = Hs^2/16, the peak, ITTC's mean period) and the sea (significant height of
// a 30-minute record, decay with depth, circular orbits, seeded reproducibility).

#include "uuvtrack/environment/waves.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace uuvtrack {
namespace {



/// The n-th moment of S by the trapezoidal rule on a fine grid far beyond the spectrum's band.
double moment(const WaveSpectrum& s, int n) {
  const double lo = 0.05 * s.peak_frequency(), hi = 60.0 * s.peak_frequency();
  const int steps = 400000;
  const double h = (hi - lo) / steps;
  double sum = 0;
  for (int i = 0; i <= steps; ++i) {
    const double w = lo + i * h;
    sum += (i == 0 || i == steps ? 0.5 : 1.0) * std::pow(w, n) * s.density(w);
  }
  return sum * h;
}

/// The omega of the largest S on a grid of step 1e-4 rad/s.
double argmax(const WaveSpectrum& s) {
  double best = 0, at = 0;
  for (double w = 0.05; w < 5.0; w += 1e-4)
    if (s.density(w) > best) best = s.density(w), at = w;
  return at;
}

WaveSpectrumParams jonswap(double Hs, double Tp, double gamma) {
  WaveSpectrumParams p;
  p.kind = WaveSpectrumKind::Jonswap;
  p.Hs = Hs, p.Tp = Tp, p.gamma = gamma;
  return p;
}

TEST(WaveSpectrum, EverySpectrumHasM0OfHsSquaredOver16AndItsPeakAtTp) {
  WaveSpectrumParams pm;
  pm.kind = WaveSpectrumKind::PiersonMoskowitz;
  pm.Hs = 2.0, pm.Tp = 9.0;
  for (const WaveSpectrumParams& p :
       {jonswap(0.5, 6.0, 3.3), jonswap(3.0, 11.0, 5.0), jonswap(1.0, 7.0, 1.0), pm}) {
    const WaveSpectrum s(p);
    EXPECT_NEAR(moment(s, 0), p.Hs * p.Hs / 16.0, 1e-3 * p.Hs * p.Hs / 16.0) << p.gamma;
    EXPECT_NEAR(argmax(s), 2 * kPi / p.Tp, 2e-4) << p.gamma;
  }
}

TEST(WaveSpectrum, IttcHasM0OfHsSquaredOver16AndTheMeanPeriodT1) {
  WaveSpectrumParams p;
  p.kind = WaveSpectrumKind::Ittc;
  p.Hs = 1.5, p.T1 = 5.0;
  const WaveSpectrum s(p);
  const double m0 = moment(s, 0), m1 = moment(s, 1);
  EXPECT_NEAR(m0, p.Hs * p.Hs / 16.0, 1e-3 * m0);
  EXPECT_NEAR(2 * kPi * m0 / m1, p.T1, 1e-3 * p.T1);
  EXPECT_NEAR(argmax(s), s.peak_frequency(), 2e-4);
}

WaveSpectrumParams torsethaugen(double Hs, double Tp) {
  WaveSpectrumParams p;
  p.kind = WaveSpectrumKind::Torsethaugen;
  p.Hs = Hs, p.Tp = Tp;
  return p;
}

// Wind seas (Tp below Tf = 6.6 Hs^(1/3)) and a swell (above it), Hs 0.5 to 6 m: m0 within 5 %
// of Hs^2 / 16 (the model is not rescaled), the largest density within 2 % of 2 pi / Tp, and
// the second part's peak where it should be (the swell beside a wind sea at Tf + 2 s).
TEST(WaveSpectrum, TorsethaugenHasM0NearHsSquaredOver16AndItsPeakAtTp) {
  for (const WaveSpectrumParams& p :
       {torsethaugen(3.0, 7.0), torsethaugen(2.0, 14.0), torsethaugen(0.5, 4.0),
        torsethaugen(6.0, 10.0)}) {
    const WaveSpectrum s(p);
    const double m0 = moment(s, 0);
    std::printf("Torsethaugen Hs %g Tp %g: m0 / (Hs^2/16) = %.4f, peak %.4f rad/s\n", p.Hs, p.Tp,
                m0 / (p.Hs * p.Hs / 16.0), argmax(s));
    EXPECT_NEAR(m0, p.Hs * p.Hs / 16.0, 0.05 * p.Hs * p.Hs / 16.0) << p.Hs << " " << p.Tp;
    EXPECT_NEAR(argmax(s), 2 * kPi / p.Tp, 0.02 * 2 * kPi / p.Tp) << p.Hs << " " << p.Tp;
    EXPECT_LT(s.lowest_peak_frequency(), s.highest_peak_frequency());
  }
  // The wind sea Hs 3 m, Tp 7 s has its swell at Tf + 2 s: a local maximum of S there.
  const WaveSpectrum wind(torsethaugen(3.0, 7.0));
  const double Tf = 6.6 * std::cbrt(3.0), w_swell = 2 * kPi / (Tf + 2);
  EXPECT_NEAR(wind.lowest_peak_frequency(), w_swell, 1e-12);
  EXPECT_GT(wind.density(w_swell), wind.density(0.9 * w_swell));
  EXPECT_THROW(WaveSpectrum(torsethaugen(0.0, 7.0)), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum(torsethaugen(1.0, 0.0)), std::invalid_argument);
}

TEST(WaveSpectrum, PiersonMoskowitzFromTheWindIsTheClassicForm) {
  const double U = 15.0, g = 9.81;
  const WaveSpectrum s(pierson_moskowitz_from_wind(U));
  for (double w : {0.4, 0.6, 1.0, 2.0}) {
    const double classic = 8.1e-3 * g * g * std::pow(w, -5) * std::exp(-0.74 * std::pow(g / (U * w), 4));
    EXPECT_NEAR(s.density(w), classic, 1e-12 * (1 + classic)) << w;
  }
}

TEST(WaveSpectrum, BadParametersAreRefused) {
  EXPECT_THROW(WaveSpectrum(jonswap(0.0, 6.0, 3.3)), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum(jonswap(0.5, -1.0, 3.3)), std::invalid_argument);
  EXPECT_THROW(WaveSpectrum(jonswap(0.5, 6.0, 0.5)), std::invalid_argument);
}

WavesParams sea(double Hs, double Tp, std::optional<double> spreading, int n = 200) {
  WavesParams w;
  w.spectrum = jonswap(Hs, Tp, 3.3);
  w.direction = 0.4;
  w.spreading = spreading;
  w.components = n;
  return w;
}

TEST(Waves, ASeaOf30MinutesHasItsSignificantHeightWithinTenPercentOfHs) {
  for (std::uint64_t run : {0, 1, 2}) {
    const Waves waves(sea(0.5, 6.0, 1.0), 1, run);
    double sum = 0, sum_sq = 0;
    int n = 0;
    for (double t = 0; t < 1800.0; t += 0.25, ++n) {
      const double z = waves.elevation(t, 3.0, -2.0);
      sum += z, sum_sq += z * z;
    }
    const double mean = sum / n, variance = sum_sq / n - mean * mean;
    EXPECT_NEAR(4.0 * std::sqrt(variance), 0.5, 0.05) << "run " << run;
  }
}

TEST(Waves, TheVelocityDecaysAsExpKzOnCircularOrbits) {
  // One component: the particle speed is a omega e^(-k z) at every instant, the acceleration's
  // a omega^2 e^(-k z), and the velocity turns with the phase (a circle).
  WavesParams p = sea(0.5, 6.0, std::nullopt, 1);
  p.omega_min = 1.0, p.omega_max = 1.01;
  const Waves waves(p, 3, 0);
  const Waves::Component& c = waves.components().front();
  for (double depth : {0.0, 1.0, 3.0, 10.0})
    for (double t : {0.0, 1.3, 4.1}) {
      const WaveKinematics w = waves.at(t, Vec3(1.0, 2.0, depth));
      const double decay = std::exp(-c.k * depth);
      EXPECT_NEAR(w.velocity.norm(), c.amplitude * c.omega * decay, 1e-12) << depth;
      EXPECT_NEAR(w.acceleration.norm(), c.amplitude * c.omega * c.omega * decay, 1e-12);
      EXPECT_NEAR(w.velocity.dot(w.acceleration), 0.0, 1e-12);  // a circle: a is normal to v
      // horizontal velocity along the main direction (long-crested)
      EXPECT_NEAR(w.velocity.y() * std::cos(0.4) - w.velocity.x() * std::sin(0.4), 0.0, 1e-12);
    }
}

TEST(Waves, TheVelocityAndAccelerationAreTheTimeDerivatives) {
  const Waves waves(sea(1.0, 7.0, 2.0), 5, 0);
  const Vec3 p(4.0, -3.0, 2.0);
  const double h = 1e-4;
  for (double t : {0.0, 10.0, 100.0}) {
    // the elevation's rate is the surface's vertical velocity (up), the velocity's rate the
    // acceleration
    const double zeta_rate = (waves.elevation(t + h, p.x(), p.y()) -
                              waves.elevation(t - h, p.x(), p.y())) / (2 * h);
    EXPECT_NEAR(-waves.at(t, Vec3(p.x(), p.y(), 0.0)).velocity.z(), zeta_rate, 1e-6);
    const Vec3 a = (waves.at(t + h, p).velocity - waves.at(t - h, p).velocity) / (2 * h);
    EXPECT_LT((a - waves.at(t, p).acceleration).norm(), 1e-6);
  }
}

TEST(Waves, TheVelocityVarianceAtDepthIsTheSpectralOne) {
  // Var(horizontal + vertical velocity) at depth d = sum a^2 omega^2 e^(-2kd) = 2 int omega^2
  // S e^(-2 omega^2 d / g): over a 30-minute record, within 10 %.
  const double depth = 3.0;
  const Waves waves(sea(0.5, 6.0, 1.0), 2, 0);
  double expected = 0;
  for (const Waves::Component& c : waves.components())
    expected += c.amplitude * c.amplitude * c.omega * c.omega * std::exp(-2 * c.k * depth);
  double sum_sq = 0;
  int n = 0;
  for (double t = 0; t < 1800.0; t += 0.25, ++n)
    sum_sq += waves.at(t, Vec3(0, 0, depth)).velocity.squaredNorm();
  EXPECT_NEAR(sum_sq / n, expected, 0.1 * expected);
  // and the surface's is larger by the decay
  EXPECT_LT(expected, 0.5 * 2.0 * moment(waves.spectrum(), 2));
}

TEST(Waves, ASeededSeaIsReproducibleAndAnotherRunIsAnotherSea) {
  const Waves a(sea(0.5, 6.0, 1.0), 7, 4), b(sea(0.5, 6.0, 1.0), 7, 4), c(sea(0.5, 6.0, 1.0), 7, 5);
  for (double t : {0.0, 12.5, 600.0}) {
    const WaveKinematics wa = a.at(t, Vec3(1, 2, 3)), wb = b.at(t, Vec3(1, 2, 3));
    EXPECT_EQ(wa.elevation, wb.elevation);
    EXPECT_EQ(wa.velocity, wb.velocity);
    EXPECT_NE(wa.elevation, c.at(t, Vec3(1, 2, 3)).elevation);
  }
}

TEST(Waves, SpreadingSpreadsTheDirectionsAroundTheMainOne) {
  const Waves narrow(sea(0.5, 6.0, std::nullopt), 1, 0), wide(sea(0.5, 6.0, 1.0), 1, 0);
  double spread = 0;
  for (const Waves::Component& c : wide.components()) {
    const double off = std::atan2(c.sin_beta, c.cos_beta) - 0.4;
    EXPECT_LE(std::abs(off), kPi / 2 + 1e-12);
    spread += off * off;
  }
  // cos^2 on [-pi/2, pi/2]: variance pi^2/12 - 1/2 = 0.32 rad^2
  EXPECT_NEAR(spread / 200.0, kPi * kPi / 12 - 0.5, 0.08);
  for (const Waves::Component& c : narrow.components())
    EXPECT_DOUBLE_EQ(std::atan2(c.sin_beta, c.cos_beta), 0.4);
}

}  // namespace
}  // namespace uuvtrack
