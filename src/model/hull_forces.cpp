#include "uuvtrack/model/hull_forces.h"

#include <array>
#include <cmath>

namespace uuvtrack::gnc {

namespace {

// Hoerner's curve, digitized (MSS/PVS's table): B / (2T) and the 2-D drag coefficient there.
constexpr std::array<double, 20> kBeamOverTwiceDraft{
    0.0109, 0.1766, 0.3530, 0.4519, 0.4728, 0.4929, 0.4933, 0.5585, 0.6464, 0.8336,
    0.9880, 1.3081, 1.6392, 1.8600, 2.3129, 2.6000, 3.0088, 3.4508, 3.7379, 4.0031};
constexpr std::array<double, 20> kCrossFlowCoefficient{
    1.9661, 1.9657, 1.8976, 1.7872, 1.5837, 1.2786, 1.2108, 1.0836, 0.9986, 0.8796,
    0.8284, 0.7599, 0.6914, 0.6571, 0.6307, 0.5962, 0.5868, 0.5859, 0.5599, 0.5593};

constexpr double kOswaldEfficiency = 0.7;

}  // namespace

double Hoerner(double B, double T) {
  const double ratio = B / (2 * T);
  const auto& xs = kBeamOverTwiceDraft;
  const auto& ys = kCrossFlowCoefficient;
  if (!(ratio > xs.front())) return ys.front();  // held below the curve (and for NaN's sake)
  if (ratio >= xs.back()) return ys.back();
  size_t k = 1;
  while (xs[k] < ratio) ++k;  // xs[k-1] < ratio <= xs[k]
  const double s = (ratio - xs[k - 1]) / (xs[k] - xs[k - 1]);
  return ys[k - 1] + s * (ys[k] - ys[k - 1]);
}

Vec6 crossFlowDrag(double L, double B, double T, const Vec6& nu_r, double rho, int strips) {
  const double dx = L / strips;
  const double per_speed_squared = 0.5 * rho * T * Hoerner(B, T) * dx;  // N s^2/m^2 per strip
  const double v_r = nu_r[1], r = nu_r[5];
  double Y = 0, N = 0;
  double x = -L / 2;
  for (int i = 0; i <= strips; ++i, x += dx) {  // strips + 1 stations, both ends included
    const double v_local = v_r + x * r;          // the strip's sway speed, m/s
    const double f = per_speed_squared * std::abs(v_local) * v_local;
    Y -= f;
    N -= x * f;
  }
  Vec6 tau = Vec6::Zero();
  tau[1] = Y;
  tau[5] = N;
  return tau;
}

Vec6 forceLiftDrag(double b, double S, double CD_0, double alpha, double U_r, double rho) {
  const double aspect = b * b / S;
  const double lift_slope = kPi * aspect / (1 + std::sqrt(1 + (aspect / 2) * (aspect / 2)));
  const double CL = lift_slope * alpha;
  const double CD = CD_0 + CL * CL / (kPi * kOswaldEfficiency * aspect);
  const double dynamic = 0.5 * rho * U_r * U_r * S;  // N per unit coefficient
  const double drag = dynamic * CD, lift = dynamic * CL;
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Vec6 tau = Vec6::Zero();
  tau[0] = -ca * drag + sa * lift;
  tau[2] = -sa * drag - ca * lift;
  return tau;
}

}  // namespace uuvtrack::gnc
