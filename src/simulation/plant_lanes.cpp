#include "simulation/plant_lanes.h"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>

#include "core/cpu_features.h"
#include "model/vehicle_dynamics.h"
#include "model/lane_moves.h"

namespace uuvtrack {

namespace {

using Lanes = RunLanes;
using Inputs = const PlantStepInputs* const[kRunLanes];  // each lane's, by pointer
using lane_moves::load_lanes;
using lane_moves::store_lanes;
using lane_moves::transpose;

/// The stage's attitude: Attitude(base, eta_base, eta) lane by lane. Its small-angle rotation
/// is computed for all lanes at once (roll's kept where it did not move, as the constructor
/// does); a lane where the constructor takes another branch (no move at all, or a move beyond
/// 0.01 rad: sin and cos anew) gets the constructor's own answer.
[[gnu::always_inline]] inline AttitudeOf<Lanes> stage_attitude(bool roll_held,
                                                               const AttitudeOf<Lanes>& base,
                                                               const Lanes* eta_base,
                                                               const Lanes* eta, const Inputs& in) {
  const Lanes d_phi = eta[kPhi] - eta_base[kPhi], d_theta = eta[kTheta] - eta_base[kTheta],
              d_psi = eta[kPsi] - eta_base[kPsi];
  AttitudeOf<Lanes> a = base;  // roll held: phi stays 0, the constructor keeps base's roll
  const auto roll_still = d_phi == 0.0;
  if (!roll_held) {
    rotate_small(base.sphi, base.cphi, d_phi, a.sphi, a.cphi);
    a.sphi = roll_still ? base.sphi : a.sphi;
    a.cphi = roll_still ? base.cphi : a.cphi;
  }
  rotate_small(base.st, base.ct, d_theta, a.st, a.ct);
  rotate_small(base.sp, base.cp, d_psi, a.sp, a.cp);
  const auto unmoved = roll_still & (d_theta == 0.0) & (d_psi == 0.0);
  const auto far =
      (magnitude(d_phi) > 0.01) | (magnitude(d_theta) > 0.01) | (magnitude(d_psi) > 0.01);
  const auto other_branch = unmoved | far;
  for (int l = 0; l < kRunLanes; ++l) {
    if (!other_branch[l]) continue;
    Vec6 from, to;
    for (int i = 0; i < 6; ++i) from[i] = eta_base[i][l], to[i] = eta[i][l];
    const Attitude own(in[l]->attitude, from, to);
    a.sphi[l] = own.sphi, a.cphi[l] = own.cphi;
    a.st[l] = own.st, a.ct[l] = own.ct, a.sp[l] = own.sp, a.cp[l] = own.cp;
  }
  return a;
}

/// Components [i, i + 4) of the four runs' vectors `member` as four lanes each, into out.
template <bool kShuffle, typename Get>
[[gnu::always_inline]] inline void gather_four(const Inputs& in, int i, const Get& member,
                                               Lanes* out) {
  if constexpr (kShuffle) {
    Lanes r[4];
    for (int l = 0; l < kRunLanes; ++l) r[l] = load_lanes(member(*in[l]) + i);
    transpose(r);
    for (int j = 0; j < 4; ++j) out[i + j] = r[j];
  } else {
    for (int l = 0; l < kRunLanes; ++l)
      for (int j = 0; j < 4; ++j) out[i + j][l] = member(*in[l])[i + j];
  }
}

/// The four runs' six-vectors `member` as six lanes.
template <bool kShuffle, typename Get>
[[gnu::always_inline]] inline void gather_six(const Inputs& in, const Get& member,
                                              Lanes (&out)[6]) {
  gather_four<kShuffle>(in, 0, member, out);
  for (int l = 0; l < kRunLanes; ++l) {
    out[4][l] = member(*in[l])[4];
    out[5][l] = member(*in[l])[5];
  }
}

/// rk4_step_with_input (rk4.h) over the model's state_derivative for the four lanes: each stage's
/// state x + (h/2) k, and x + (h/6) (((k1 + 2 k2) + 2 k3) + k4), in Eigen's order. kShuffle:
/// the runs' vectors go in and out of lanes by 4 x 4 transposes (fast with AVX2; SSE2 does
/// better element by element). kTauVaries: some lane's tau varies over the step (a held
/// lane's tau then serves as its tau_mid and tau_end too, the same bits).
template <bool kShuffle, bool kTauVaries>
[[gnu::always_inline]] inline void rk4_lanes(const VehicleShape& shape_given,
                                             const VehicleConstants<Lanes>& c, const Inputs& in,
                                             double h,
                                             Vec12 (&x_next)[kRunLanes]) {
  const VehicleShape shape = shape_given;  // a local copy: no store can change its branches
  Lanes x[12], tau[6], d_start[6], d_mid[6], d_end[6];
  for (int i = 0; i < 12; i += 4)
    gather_four<kShuffle>(
        in, i, [](const PlantStepInputs& s) { return s.x.data(); }, x);
  gather_six<kShuffle>(
      in, [](const PlantStepInputs& s) { return s.tau.data(); }, tau);
  Lanes tau_mid_varying[6], tau_end_varying[6];
  if constexpr (kTauVaries) {
    gather_six<kShuffle>(
        in, [](const PlantStepInputs& s) { return s.tau_varies ? s.tau_mid.data() : s.tau.data(); },
        tau_mid_varying);
    gather_six<kShuffle>(
        in, [](const PlantStepInputs& s) { return s.tau_varies ? s.tau_end.data() : s.tau.data(); },
        tau_end_varying);
  }
  const Lanes* tau_mid = kTauVaries ? tau_mid_varying : tau;
  const Lanes* tau_end = kTauVaries ? tau_end_varying : tau;
  gather_six<kShuffle>(
      in, [](const PlantStepInputs& s) { return s.delta_start.data(); }, d_start);
  gather_six<kShuffle>(
      in, [](const PlantStepInputs& s) { return s.delta_mid.data(); }, d_mid);
  gather_six<kShuffle>(
      in, [](const PlantStepInputs& s) { return s.delta_end.data(); }, d_end);
  const double* const attitude_rows[kRunLanes] = {&in[0]->attitude.sphi, &in[1]->attitude.sphi,
                                                  &in[2]->attitude.sphi, &in[3]->attitude.sphi};
  const AttitudeOf<Lanes> base = lane_moves::attitude_columns<kShuffle>(attitude_rows);
  const double half_h = 0.5 * h;
  Lanes k1[12], k2[12], k3[12], k4[12], stage[12];
  // (No lambda here: a lambda does not take its caller's target("avx2"), nor its inlining.)
  using dynamics::state_derivative;
  state_derivative(shape, c, base, x + 6, tau, d_start, k1);  // stage 1: x itself, its attitude
  for (int i = 0; i < 12; ++i) stage[i] = x[i] + half_h * k1[i];
  state_derivative(shape, c, stage_attitude(shape.roll_held, base, x, stage, in), stage + 6, tau_mid, d_mid, k2);
  for (int i = 0; i < 12; ++i) stage[i] = x[i] + half_h * k2[i];
  state_derivative(shape, c, stage_attitude(shape.roll_held, base, x, stage, in), stage + 6, tau_mid, d_mid, k3);
  for (int i = 0; i < 12; ++i) stage[i] = x[i] + h * k3[i];
  state_derivative(shape, c, stage_attitude(shape.roll_held, base, x, stage, in), stage + 6, tau_end, d_end, k4);
  const double sixth_h = h / 6.0;
  for (int i = 0; i < 12; i += 4) {
    Lanes next[4];
    for (int j = 0; j < 4; ++j)
      next[j] = x[i + j] + sixth_h * (k1[i + j] + 2.0 * k2[i + j] + 2.0 * k3[i + j] + k4[i + j]);
    if constexpr (kShuffle) {
      transpose(next);
      for (int l = 0; l < kRunLanes; ++l) store_lanes(x_next[l].data() + i, next[l]);
    } else {
      for (int l = 0; l < kRunLanes; ++l)
        for (int j = 0; j < 4; ++j) x_next[l][i + j] = next[j][l];
    }
  }
}

template <bool kTauVaries>
void rk4_lanes_sse2(const VehicleShape& shape, const VehicleConstants<Lanes>& c,
                    const Inputs& in, double h, Vec12 (&x_next)[kRunLanes]) {
  rk4_lanes<false, kTauVaries>(shape, c, in, h, x_next);
}

#if defined(__x86_64__)
template <bool kTauVaries>
__attribute__((target("avx2"))) void rk4_lanes_avx2(const VehicleShape& shape,
                                                    const VehicleConstants<Lanes>& c,
                                                    const Inputs& in, double h,
                                                    Vec12 (&x_next)[kRunLanes]) {
  rk4_lanes<true, kTauVaries>(shape, c, in, h, x_next);
}

#endif

}  // namespace

bool PlantLanes::can_share(const std::vector<const VehicleModel*>& models) {
  if (models.empty() || models.size() > static_cast<size_t>(kRunLanes)) return false;
  for (const VehicleModel* m : models)
    if (!(m->shape() == models[0]->shape())) return false;
  return true;
}

void PlantLanes::set_vehicle(int lane, const VehicleModel& model) {
  if (lane < 0 || lane >= kRunLanes) throw std::invalid_argument("PlantLanes: no such lane");
  if (shape_set_ && !(model.shape() == shape_))
    throw std::invalid_argument(
        "PlantLanes: the vehicle's model takes other branches (M, roll, DOF set) than the "
        "other lanes'");
  shape_ = model.shape();
  shape_set_ = true;
  lane_moves::set_lane(c_, lane, model.constants());
}

void PlantLanes::rk4_step(const PlantStepInputs (&in)[kRunLanes], double h,
                          Vec12 (&x_next)[kRunLanes]) const {
  const PlantStepInputs* const by_pointer[kRunLanes] = {&in[0], &in[1], &in[2], &in[3]};
  rk4_step(by_pointer, h, x_next);
}

void PlantLanes::rk4_step(const Inputs& in, double h, Vec12 (&x_next)[kRunLanes]) const {
  const bool tau_varies =
      in[0]->tau_varies || in[1]->tau_varies || in[2]->tau_varies || in[3]->tau_varies;
#if defined(__x86_64__)
  if (widest_ && processor_has_avx2()) {
    if (tau_varies)
      rk4_lanes_avx2<true>(shape_, c_, in, h, x_next);
    else
      rk4_lanes_avx2<false>(shape_, c_, in, h, x_next);
    return;
  }
#endif
  if (tau_varies)
    rk4_lanes_sse2<true>(shape_, c_, in, h, x_next);
  else
    rk4_lanes_sse2<false>(shape_, c_, in, h, x_next);
}

}  // namespace uuvtrack
