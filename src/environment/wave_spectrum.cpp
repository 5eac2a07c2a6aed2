#include "uuvtrack/environment/wave_spectrum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

WaveSpectrumParams pierson_moskowitz_from_wind(double wind_speed) {
  // B = 0.74 (g/U)^4 = (5/4) wp^4 and A = 8.1e-3 g^2 = B Hs^2 / 4.
  if (!(wind_speed > 0) || !std::isfinite(wind_speed))
    throw std::invalid_argument("Pierson-Moskowitz: the wind speed must be positive (m/s)");
  const double B = 0.74 * std::pow(kGravity / wind_speed, 4);
  WaveSpectrumParams p;
  p.kind = WaveSpectrumKind::PiersonMoskowitz;
  p.Tp = 2 * kPi / std::pow(0.8 * B, 0.25);
  p.Hs = std::sqrt(4 * 8.1e-3 * kGravity * kGravity / B);
  return p;
}

std::string wave_spectrum_name(WaveSpectrumKind kind) {
  switch (kind) {
    case WaveSpectrumKind::PiersonMoskowitz: return "pierson_moskowitz";
    case WaveSpectrumKind::Ittc: return "ittc";
    case WaveSpectrumKind::Jonswap: return "jonswap";
    case WaveSpectrumKind::Torsethaugen: return "torsethaugen";
  }
  return "unknown";
}

WaveSpectrum::WaveSpectrum(const WaveSpectrumParams& params) : p_(params) {
  if (!(p_.Hs > 0) || !std::isfinite(p_.Hs))
    throw std::invalid_argument("wave spectrum: Hs must be positive (m)");
  if (p_.kind == WaveSpectrumKind::Torsethaugen) {
    if (!(p_.Tp > 0) || !std::isfinite(p_.Tp))
      throw std::invalid_argument("wave spectrum: Tp must be positive (s)");
    make_torsethaugen();
    return;
  }
  if (p_.kind == WaveSpectrumKind::Ittc) {
    if (!(p_.T1 > 0) || !std::isfinite(p_.T1))
      throw std::invalid_argument("ITTC spectrum: T1 must be positive (s)");
    B_ = std::pow(2 * kPi / (std::tgamma(0.75) * p_.T1), 4);
    omega_p_ = std::pow(0.8 * B_, 0.25);
  } else {
    if (!(p_.Tp > 0) || !std::isfinite(p_.Tp))
      throw std::invalid_argument("wave spectrum: Tp must be positive (s)");
    omega_p_ = 2 * kPi / p_.Tp;
    B_ = 1.25 * std::pow(omega_p_, 4);
  }
  A_ = B_ * p_.Hs * p_.Hs / 4.0;  // m0 = A / (4 B) = Hs^2 / 16
  if (p_.kind != WaveSpectrumKind::Jonswap) return;
  if (!(p_.gamma >= 1) || !std::isfinite(p_.gamma))
    throw std::invalid_argument("JONSWAP spectrum: gamma must be at least 1");
  // m0 of the enhanced shape = m0 of Pierson-Moskowitz + the integral of S_PM (gamma^r - 1),
  // which is negligible beyond 12 sigma of the peak: Simpson's rule over that band.
  const double lo = omega_p_ * (1 - 12 * 0.07), hi = omega_p_ * (1 + 12 * 0.09);
  const int n = 4000;  // even
  const double h = (hi - lo) / n;
  double extra = 0;
  for (int i = 0; i <= n; ++i) {
    const double w = lo + i * h;
    const double f = shape(w) - A_ * std::pow(w, -5) * std::exp(-B_ / std::pow(w, 4));
    extra += (i == 0 || i == n ? 1 : (i % 2 == 1 ? 4 : 2)) * f;
  }
  extra *= h / 3;
  scale_ = m0() / (m0() + extra);
}

double WaveSpectrum::shape(double omega) const {
  const double pm = A_ * std::pow(omega, -5) * std::exp(-B_ / std::pow(omega, 4));
  if (p_.kind != WaveSpectrumKind::Jonswap) return pm;
  const double sigma = omega <= omega_p_ ? 0.07 : 0.09;
  const double d = (omega - omega_p_) / (sigma * omega_p_);
  return pm * std::pow(p_.gamma, std::exp(-0.5 * d * d));
}

double WaveSpectrum::density(double omega) const {
  if (!(omega > 0)) return 0;
  if (p_.kind == WaveSpectrumKind::Torsethaugen)
    return wind_.density(omega) + swell_.density(omega);
  return scale_ * shape(omega);
}

double WaveSpectrum::lowest_peak_frequency() const {
  if (p_.kind != WaveSpectrumKind::Torsethaugen) return omega_p_;
  return 2 * kPi / std::max(wind_.Tp, swell_.Tp);
}

double WaveSpectrum::highest_peak_frequency() const {
  if (p_.kind != WaveSpectrumKind::Torsethaugen) return omega_p_;
  return 2 * kPi / std::min(wind_.Tp, swell_.Tp);
}

// Torsethaugen's model. Each peak is the generalised shape (f Tp)^-N exp(-(N/M) (f Tp)^-M),
// whose integral over f Tp is 1 / G0, times a JONSWAP enhancement gamma^r of integral about
// 1 / A_gamma (A_gamma fitted by Torsethaugen as a function of N and M).
WaveSpectrum::Peak WaveSpectrum::peak(double Hs, double Tp, double gamma, double N, double M) {
  Peak k;
  k.Hs = Hs;
  k.Tp = Tp;
  k.gamma = gamma;
  k.N = N;
  k.M = M;
  const double a = (N - 1) / M;
  k.G0 = M * std::pow(N / M, a) / std::tgamma(a);
  const double f1 = 4.1 * std::pow(N - (2.0 * std::pow(M, 0.28) - 5.3), 0.96 - 1.45 * std::pow(M, 0.1));
  const double f2 = (2.2 * std::pow(M, -3.3) + 0.57) * std::pow(N, 0.53 - 0.58 * std::pow(M, 0.37)) +
                    0.94 - 1.04 * std::pow(M, -1.9);
  k.A_gamma = gamma > 1 ? (1 + f1 * std::pow(std::log(gamma), f2)) / gamma : 1.0;
  return k;
}

double WaveSpectrum::Peak::density(double omega) const {
  if (Hs <= 0) return 0;
  const double x = omega / (2 * kPi) * Tp;  // f Tp
  const double sigma = x < 1 ? 0.07 : 0.09;
  const double r = std::exp(-(x - 1) * (x - 1) / (2 * sigma * sigma));
  // S(f) = G0 A_gamma Hs^2 Tp / 16 (...), and S(w) = S(f) / (2 pi).
  return G0 * A_gamma * Hs * Hs * Tp / (16 * 2 * kPi) * std::pow(x, -N) *
         std::exp(-(N / M) * std::pow(x, -M)) * std::pow(gamma, r);
}

void WaveSpectrum::make_torsethaugen() {
  const double Hs = p_.Hs, Tp = p_.Tp;
  const double Tf = 6.6 * std::cbrt(Hs);  // s: the period of a fully developed sea of Hs
  const double N = 0.5 * std::sqrt(Hs) + 3.2;
  // The enhancement of a wind sea of height H peaking at period T (Torsethaugen's fit).
  const auto wind_gamma = [&](double H, double T) {
    return 35.0 * (1 + 3.5 * std::exp(-Hs)) * std::pow(2 * kPi / kGravity * H / (T * T), 0.857);
  };
  if (Tp < Tf) {  // a wind sea, with a swell beside it
    const double Tl = 2.0 * std::sqrt(Hs);
    const double e = (Tf - Tp) / (Tf - Tl);
    const double Rw = 0.3 * std::exp(-(e / 0.5) * (e / 0.5)) + 0.7;
    const double Hw = Rw * Hs, Hsw = std::sqrt(1 - Rw * Rw) * Hs;
    wind_ = peak(Hw, Tp, wind_gamma(Hw, Tp), N, 4.0);
    swell_ = peak(Hsw, Tf + 2.0, 1.0, N, 4.0);
  } else {  // a swell, with a young wind sea below its period
    const double e = (Tp - Tf) / (25.0 - Tf);
    const double Rs = 0.4 * std::exp(-(e / 0.3) * (e / 0.3)) + 0.6;
    const double Hsw = Rs * Hs, Hw = std::sqrt(1 - Rs * Rs) * Hs;
    const double Mw = 4.0 * (1 - 0.7 * std::exp(-Hs / 3.0));
    const double steepness = 0.08 * (1 - std::exp(-Hs / 3.0));
    const Peak shape_only = peak(Hw, 1.0, 1.0, N, Mw);  // for its G0
    const double Tw = std::pow(shape_only.G0 * Hw * Hw / (16 * steepness * std::pow(0.4, N)),
                               1.0 / (N - 1));
    wind_ = peak(Hw, Tw, 1.0, N, Mw);
    swell_ = peak(Hsw, Tp, wind_gamma(Hs, Tf) * (1 + 6.0 * e), N, 4.0);
  }
  omega_p_ = 2 * kPi / Tp;
}

}  // namespace uuvtrack
