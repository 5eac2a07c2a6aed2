#include "uuvtrack/environment/wave_spectrum.h"

#include <cmath>
#include <stdexcept>

#include "uuvtrack/core/types.h"

namespace uuvtrack {

namespace {

constexpr double kG = 9.81;  // m/s^2
}  // namespace

WaveSpectrumParams pierson_moskowitz_from_wind(double wind_speed) {
  // B = 0.74 (g/U)^4 = (5/4) wp^4 and A = 8.1e-3 g^2 = B Hs^2 / 4.
  if (!(wind_speed > 0) || !std::isfinite(wind_speed))
    throw std::invalid_argument("Pierson-Moskowitz: the wind speed must be positive (m/s)");
  const double B = 0.74 * std::pow(kG / wind_speed, 4);
  WaveSpectrumParams p;
  p.kind = WaveSpectrumKind::PiersonMoskowitz;
  p.Tp = 2 * kPi / std::pow(0.8 * B, 0.25);
  p.Hs = std::sqrt(4 * 8.1e-3 * kG * kG / B);
  return p;
}

std::string wave_spectrum_name(WaveSpectrumKind kind) {
  switch (kind) {
    case WaveSpectrumKind::PiersonMoskowitz: return "pierson_moskowitz";
    case WaveSpectrumKind::Ittc: return "ittc";
    case WaveSpectrumKind::Jonswap: return "jonswap";
  }
  return "unknown";
}

WaveSpectrum::WaveSpectrum(const WaveSpectrumParams& params) : p_(params) {
  if (!(p_.Hs > 0) || !std::isfinite(p_.Hs))
    throw std::invalid_argument("wave spectrum: Hs must be positive (m)");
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
  return scale_ * shape(omega);
}

}  // namespace uuvtrack
