// The MSS / PythonVehicleSimulator GNC functions (see include/uuvtrack/model/gnc.h). The formulas
// follow MSS's and PVS's term by term, so the results agree with theirs to rounding.

#include "uuvtrack/model/gnc.h"

#include <cmath>

namespace uuvtrack::gnc {

Mat3 Smtrx(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a[2], a[1],  //
      a[2], 0.0, -a[0],   //
      -a[1], a[0], 0.0;
  return S;
}

Mat6 Hmtrx(const Vec3& r) {
  Mat6 H = Mat6::Identity();
  H.block<3, 3>(0, 3) = Smtrx(r).transpose();
  return H;
}

double ssa(double angle) {
  constexpr double kTwoPi = 2.0 * kPi;
  // fmod is exact and takes the dividend's sign; Python's % (PVS) and MATLAB's mod (MSS)
  // take the divisor's, hence the shift of a negative remainder.
  double m = std::fmod(angle + kPi, kTwoPi);
  if (m < 0.0) m += kTwoPi;
  const double a = m - kPi;
  // A remainder of -1e-17 shifts to 2 pi after rounding, which would give +pi.
  return a < kPi ? a : -kPi;
}

Mat3 Rzyx(double phi, double theta, double psi) {
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  const double cth = std::cos(theta), sth = std::sin(theta);
  const double cpsi = std::cos(psi), spsi = std::sin(psi);
  Mat3 R;
  R << cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth,  //
      spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,   //
      -sth, cth * sphi, cth * cphi;
  return R;
}

Mat3 Tzyx(double phi, double theta) {
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  const double cth = std::cos(theta), sth = std::sin(theta);
  Mat3 T;
  T << 1.0, sphi * sth / cth, cphi * sth / cth,  //
      0.0, cphi, -sphi,                          //
      0.0, sphi / cth, cphi / cth;
  return T;
}

Mat3 Tzyx_inv(double phi, double theta) {
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  const double cth = std::cos(theta), sth = std::sin(theta);
  Mat3 T_inv;
  T_inv << 1.0, 0.0, -sth,    //
      0.0, cphi, cth * sphi,  //
      0.0, -sphi, cth * cphi;
  return T_inv;
}

Mat6 eulerang(double phi, double theta, double psi) {
  Mat6 J = Mat6::Zero();
  J.block<3, 3>(0, 0) = Rzyx(phi, theta, psi);
  J.block<3, 3>(3, 3) = Tzyx(phi, theta);
  return J;
}

Mat6 eulerang_inv(double phi, double theta, double psi) {
  Mat6 J_inv = Mat6::Zero();
  J_inv.block<3, 3>(0, 0) = Rzyx(phi, theta, psi).transpose();
  J_inv.block<3, 3>(3, 3) = Tzyx_inv(phi, theta);
  return J_inv;
}

Mat6 J_dot(const Vec6& eta, const Vec6& eta_dot) {
  const double phi = eta[kPhi], theta = eta[kTheta], psi = eta[kPsi];
  const double phi_dot = eta_dot[kPhi], theta_dot = eta_dot[kTheta];
  const Vec3 Theta_dot = eta_dot.tail<3>();

  // R_dot = R S(omega), omega = T^-1 Theta_dot the body angular velocity.
  const Vec3 omega = Tzyx_inv(phi, theta) * Theta_dot;
  const Mat3 R_dot = Rzyx(phi, theta, psi) * Smtrx(omega);

  // T_dot: d/dt of each entry of Tzyx (sec^2 = 1/cos^2, d/dtheta (1/cos) = sin/cos^2).
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  const double cth = std::cos(theta), sth = std::sin(theta);
  const double tth = sth / cth, sec = 1.0 / cth, sec2 = sec * sec;
  Mat3 T_dot;
  T_dot << 0.0, cphi * tth * phi_dot + sphi * sec2 * theta_dot,
      -sphi * tth * phi_dot + cphi * sec2 * theta_dot,  //
      0.0, -sphi * phi_dot, -cphi * phi_dot,            //
      0.0, cphi * sec * phi_dot + sphi * tth * sec * theta_dot,
      -sphi * sec * phi_dot + cphi * tth * sec * theta_dot;

  Mat6 out = Mat6::Zero();
  out.block<3, 3>(0, 0) = R_dot;
  out.block<3, 3>(3, 3) = T_dot;
  return out;
}

Vec6 attitudeEuler(const Vec6& eta, const Vec6& nu, double sample_time) {
  const Vec3 p_dot = Rzyx(eta[kPhi], eta[kTheta], eta[kPsi]) * nu.head<3>();
  const Vec3 Theta_dot = Tzyx(eta[kPhi], eta[kTheta]) * nu.tail<3>();
  Vec6 next;
  next.head<3>() = eta.head<3>() + sample_time * p_dot;
  next.tail<3>() = eta.tail<3>() + sample_time * Theta_dot;
  return next;
}

Mat6 m2c(const Mat6& M, const Vec6& nu) {
  // Only the symmetric part enters the kinetic energy T = 1/2 nu^T M nu.
  const Mat6 M_sym = 0.5 * (M + M.transpose());
  const Mat3 M11 = M_sym.block<3, 3>(0, 0);
  const Mat3 M12 = M_sym.block<3, 3>(0, 3);
  const Mat3 M21 = M12.transpose();
  const Mat3 M22 = M_sym.block<3, 3>(3, 3);
  const Vec3 nu1 = nu.head<3>(), nu2 = nu.tail<3>();
  // dT/dnu1 and dT/dnu2, the linear and angular momentum.
  const Vec3 dt_dnu1 = M11 * nu1 + M12 * nu2;
  const Vec3 dt_dnu2 = M21 * nu1 + M22 * nu2;
  Mat6 C = Mat6::Zero();
  C.block<3, 3>(0, 3) = -Smtrx(dt_dnu1);
  C.block<3, 3>(3, 0) = -Smtrx(dt_dnu1);
  C.block<3, 3>(3, 3) = -Smtrx(dt_dnu2);
  return C;
}

Mat3 m2c(const Mat3& M, const Vec3& nu) {
  const Mat3 M_sym = 0.5 * (M + M.transpose());
  Mat3 C = Mat3::Zero();
  C(0, 2) = -M_sym(1, 1) * nu[1] - M_sym(1, 2) * nu[2];
  C(1, 2) = M_sym(0, 0) * nu[0];
  C(2, 0) = -C(0, 2);
  C(2, 1) = -C(1, 2);
  return C;
}

Vec6 gvect(double W, double B, double theta, double phi, const Vec3& r_bg, const Vec3& r_bb) {
  const double sth = std::sin(theta), cth = std::cos(theta);
  const double sphi = std::sin(phi), cphi = std::cos(phi);
  Vec6 g;
  g << (W - B) * sth,                                                                        //
      -(W - B) * cth * sphi,                                                                 //
      -(W - B) * cth * cphi,                                                                 //
      -(r_bg[1] * W - r_bb[1] * B) * cth * cphi + (r_bg[2] * W - r_bb[2] * B) * cth * sphi,  //
      (r_bg[2] * W - r_bb[2] * B) * sth + (r_bg[0] * W - r_bb[0] * B) * cth * cphi,          //
      -(r_bg[0] * W - r_bb[0] * B) * cth * sphi - (r_bg[1] * W - r_bb[1] * B) * sth;
  return g;
}

}  // namespace uuvtrack::gnc
