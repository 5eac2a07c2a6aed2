#include "uuvtrack/plant_lanes.h"

#include <cmath>
#include <stdexcept>

#include "uuvtrack/paper_plant.h"

namespace uuvtrack {

namespace {

using Lanes = RunLanes;

/// The stage's attitude: Attitude(base, eta_base, eta) lane by lane. Its small-angle rotation
/// is computed for all lanes at once; a lane where the constructor takes another branch (no
/// move at all, or a move beyond 0.01 rad: sin and cos anew) gets the constructor's own answer.
/// Roll, held, moves by nothing; were it to move, the rotation of pitch and yaw would still be
/// the constructor's (only its roll's sine and cosine, unused here, would differ).
[[gnu::always_inline]] inline PitchYaw<Lanes> stage_attitude(
    const PitchYaw<Lanes>& base, const Lanes* eta_base, const Lanes* eta,
    const PlantStepInputs (&in)[kRunLanes]) {
  PitchYaw<Lanes> a;
  rotate_small(base.st, base.ct, eta[kTheta] - eta_base[kTheta], a.st, a.ct);
  rotate_small(base.sp, base.cp, eta[kPsi] - eta_base[kPsi], a.sp, a.cp);
  for (int l = 0; l < kRunLanes; ++l) {
    const double d_phi = eta[kPhi][l] - eta_base[kPhi][l];
    const double d_theta = eta[kTheta][l] - eta_base[kTheta][l];
    const double d_psi = eta[kPsi][l] - eta_base[kPsi][l];
    const bool unmoved = d_phi == 0.0 && d_theta == 0.0 && d_psi == 0.0;
    const bool far = std::abs(d_phi) > 0.01 || std::abs(d_theta) > 0.01 || std::abs(d_psi) > 0.01;
    if (!unmoved && !far) continue;
    Vec6 from, to;
    for (int i = 0; i < 6; ++i) from[i] = eta_base[i][l], to[i] = eta[i][l];
    const Attitude own(in[l].attitude, from, to);
    a.st[l] = own.st, a.ct[l] = own.ct, a.sp[l] = own.sp, a.cp[l] = own.cp;
  }
  return a;
}

/// rk4_step_with_input (rk4.h) over paper_state_derivative for the four lanes: each stage's
/// state x + (h/2) k, and x + (h/6) (((k1 + 2 k2) + 2 k3) + k4), in Eigen's order.
[[gnu::always_inline]] inline void rk4_lanes(const PaperPlantCoefficients<Lanes>& c,
                                             const PlantStepInputs (&in)[kRunLanes], double h,
                                             Vec12 (&x_next)[kRunLanes]) {
  Lanes x[12], tau[6], d_start[6], d_mid[6], d_end[6];
  PitchYaw<Lanes> base;
  for (int l = 0; l < kRunLanes; ++l) {
    const PlantStepInputs& s = in[l];
    for (int i = 0; i < 12; ++i) x[i][l] = s.x[i];
    for (int i = 0; i < 6; ++i) {
      tau[i][l] = s.tau[i];
      d_start[i][l] = s.delta_start[i];
      d_mid[i][l] = s.delta_mid[i];
      d_end[i][l] = s.delta_end[i];
    }
    base.st[l] = s.attitude.st, base.ct[l] = s.attitude.ct;
    base.sp[l] = s.attitude.sp, base.cp[l] = s.attitude.cp;
  }
  const double half_h = 0.5 * h;
  Lanes k1[12], k2[12], k3[12], k4[12], stage[12];
  paper_state_derivative(c, base, x + 6, tau, d_start, k1);  // stage 1: x itself, its attitude
  for (int i = 0; i < 12; ++i) stage[i] = x[i] + half_h * k1[i];
  paper_state_derivative(c, stage_attitude(base, x, stage, in), stage + 6, tau, d_mid, k2);
  for (int i = 0; i < 12; ++i) stage[i] = x[i] + half_h * k2[i];
  paper_state_derivative(c, stage_attitude(base, x, stage, in), stage + 6, tau, d_mid, k3);
  for (int i = 0; i < 12; ++i) stage[i] = x[i] + h * k3[i];
  paper_state_derivative(c, stage_attitude(base, x, stage, in), stage + 6, tau, d_end, k4);
  const double sixth_h = h / 6.0;
  for (int i = 0; i < 12; ++i) {
    const Lanes next = x[i] + sixth_h * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    for (int l = 0; l < kRunLanes; ++l) x_next[l][i] = next[l];
  }
}

void rk4_lanes_sse2(const PaperPlantCoefficients<Lanes>& c, const PlantStepInputs (&in)[kRunLanes],
                    double h, Vec12 (&x_next)[kRunLanes]) {
  rk4_lanes(c, in, h, x_next);
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void rk4_lanes_avx2(const PaperPlantCoefficients<Lanes>& c,
                                                    const PlantStepInputs (&in)[kRunLanes],
                                                    double h, Vec12 (&x_next)[kRunLanes]) {
  rk4_lanes(c, in, h, x_next);
}

bool has_avx2() {
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return avx2;
}
#endif

}  // namespace

void PlantLanes::set_vehicle(int lane, const VehicleModel& model) {
  if (lane < 0 || lane >= kRunLanes) throw std::invalid_argument("PlantLanes: no such lane");
  if (!model.paper_straight_line())
    throw std::invalid_argument(
        "PlantLanes: the vehicle is not of the paper's kind (diagonal M and D_L, roll held)");
  const PaperPlantCoefficients<double>& p = model.paper_coefficients();
  for (int i = 0; i < 6; ++i) {
    c_.m[i][lane] = p.m[i];
    c_.m_inv[i][lane] = p.m_inv[i];
    c_.d_lin[i][lane] = p.d_lin[i];
    c_.d_quad[i][lane] = p.d_quad[i];
  }
  c_.net[lane] = p.net;
  for (int i = 0; i < 3; ++i) c_.gm[i][lane] = p.gm[i];
}

void PlantLanes::rk4_step(const PlantStepInputs (&in)[kRunLanes], double h,
                          Vec12 (&x_next)[kRunLanes]) const {
#if defined(__x86_64__)
  if (widest_ && has_avx2()) {
    rk4_lanes_avx2(c_, in, h, x_next);
    return;
  }
#endif
  rk4_lanes_sse2(c_, in, h, x_next);
}

}  // namespace uuvtrack
