#pragma once
/// Wave elevation spectra S(omega) (m^2 s, omega in rad/s), each scaled so that its zeroth
/// moment is m0 = Hs^2 / 16 (Hs = 4 sqrt(m0), the significant wave height):
///
/// - Pierson-Moskowitz, a fully developed sea, given {Hs, Tp} or the wind speed U at 19.5 m:
///     S(w) = A w^-5 exp(-B w^-4),  B = (5/4) wp^4,  A = B Hs^2 / 4,  wp = 2 pi / Tp;
///   from the wind, the same with wp = 0.877 g / U and Hs = 0.209 U^2 / g (A = 8.1e-3 g^2,
///   B = 0.74 (g/U)^4: the classic form).
/// - ITTC (the modified Pierson-Moskowitz of the ITTC), given {Hs, T1}, T1 = 2 pi m0 / m1 the
///   mean period: the same shape with B = (2 pi / (Gamma(3/4) T1))^4 (about 691 / T1^4) and
///   A = B Hs^2 / 4 (about 173 Hs^2 / T1^4); its peak is at wp = (4 B / 5)^(1/4).
/// - JONSWAP, a fetch-limited sea, given {Hs, Tp, gamma}: the Pierson-Moskowitz shape of the
///   same peak times the peak enhancement gamma^r, r = exp(-(w - wp)^2 / (2 sigma^2 wp^2)),
///   sigma = 0.07 for w <= wp and 0.09 above, scaled by a constant (found by integration at
///   construction) so that m0 = Hs^2 / 16. gamma = 1 is Pierson-Moskowitz; 3.3 is the mean
///   JONSWAP sea.
/// - Torsethaugen, a doubly peaked North Sea spectrum of a wind sea and a swell, given {Hs, Tp}
///   (Torsethaugen 1996, as MSS's torsetSpectrum.m has it; docs/waves.md): Hs is split between
///   the two, S = S_wind + S_swell, each a generalised JONSWAP peak in the frequency f = w / 2pi,
///     S_j(w) = G0 A_gamma Hs_j^2 Tp_j / (32 pi) (f Tp_j)^-N exp(-(N/M) (f Tp_j)^-M) gamma_j^r,
///   with G0 = M (N/M)^((N-1)/M) / Gamma((N-1)/M) and A_gamma = (1 + f1 ln(gamma)^f2) / gamma
///   normalising each peak to about Hs_j^2 / 16. Tp below Tf = 6.6 Hs^(1/3) s is a wind sea with
///   the swell beside it at Tf + 2 s; above Tf, the swell peaks at Tp and the wind sea below it.
///   Not rescaled: its m0 is 1 to 3.2 % above Hs^2 / 16 (tested for Hs 0.5 to 6 m).
/// The peak of Pierson-Moskowitz and JONSWAP (and of Torsethaugen's dominant part) is at
/// wp = 2 pi / Tp.

#include <string>

namespace uuvtrack {

enum class WaveSpectrumKind { PiersonMoskowitz, Ittc, Jonswap, Torsethaugen };

struct WaveSpectrumParams {
  WaveSpectrumKind kind = WaveSpectrumKind::Jonswap;
  double Hs = 0;       ///< significant wave height, m (> 0)
  double Tp = 0;       ///< peak period, s (Pierson-Moskowitz, JONSWAP, Torsethaugen)
  double T1 = 0;       ///< mean period 2 pi m0 / m1, s (ITTC)
  double gamma = 3.3;  ///< JONSWAP's peak enhancement (>= 1)
};

/// The {Hs, Tp} of the fully developed (Pierson-Moskowitz) sea of a wind of speed U (m/s) at
/// 19.5 m above the sea.
WaveSpectrumParams pierson_moskowitz_from_wind(double wind_speed);

/// Name of a kind: "pierson_moskowitz", "ittc", "jonswap", "torsethaugen" (the scenario's keys).
std::string wave_spectrum_name(WaveSpectrumKind kind);

class WaveSpectrum {
 public:
  /// Throws std::invalid_argument on a non-positive Hs or period, or gamma < 1.
  explicit WaveSpectrum(const WaveSpectrumParams& params);
  /// S(omega), m^2 s (0 for omega <= 0).
  double density(double omega) const;
  /// The frequency of the maximum of S, rad/s.
  double peak_frequency() const { return omega_p_; }
  /// The lowest and the highest of its peaks' frequencies, rad/s (both peak_frequency() but for
  /// Torsethaugen's two peaks): the default band of a sea spans half the lowest to five times
  /// the highest.
  double lowest_peak_frequency() const;
  double highest_peak_frequency() const;
  /// Hs^2 / 16, m^2.
  double m0() const { return p_.Hs * p_.Hs / 16.0; }
  const WaveSpectrumParams& params() const { return p_; }

 private:
  /// One of Torsethaugen's two peaks (wave_spectrum.cpp).
  struct Peak {
    double Hs = 0, Tp = 0;  ///< its share of the significant height, m; its peak period, s
    double gamma = 1, N = 4, M = 4;
    double G0 = 0, A_gamma = 1;  ///< the normalisations
    double density(double omega) const;
  };
  static Peak peak(double Hs, double Tp, double gamma, double N, double M);
  void make_torsethaugen();

  double shape(double omega) const;  // before the JONSWAP scale
  WaveSpectrumParams p_;
  double A_ = 0, B_ = 0;  ///< A w^-5 exp(-B w^-4): m^2 s^-4, s^-4
  double omega_p_ = 0;    ///< rad/s
  double scale_ = 1;      ///< JONSWAP's normalisation
  Peak wind_, swell_;     ///< Torsethaugen's parts
};

}  // namespace uuvtrack
