#include "simulation/tracking_error_lanes.h"

#include <cstddef>
#include <stdexcept>

#include "model/lane_moves.h"
#include "core/cpu_features.h"

namespace uuvtrack {

namespace {

using Lanes = RunLanes;
using lane_moves::six_columns;
using lane_moves::six_rows;

/// The errors' inputs and outputs, lane by lane.
struct ErrorRows {
  const double* eta[kRunLanes];
  const double* nu[kRunLanes];
  const double* attitude[kRunLanes];  ///< sphi, cphi, st, ct, sp, cp (contiguous in Attitude)
  const double *eta_d[kRunLanes], *eta_d_dot[kRunLanes], *eta_d_ddot[kRunLanes];
  double *eta_e[kRunLanes], *omega_e[kRunLanes], *Theta_e[kRunLanes];
};

template <bool kShuffle>
[[gnu::always_inline]] inline void errors_in_lanes(const VehicleShape& shape_given,
                                                   const VehicleConstants<Lanes>& c,
                                                   const ErrorRows& r,
                                                   const bool (&keep)[kRunLanes]) {
  const VehicleShape shape = shape_given;  // a local copy: no store can change its branches
  Lanes eta[6], nu[6], eta_d[6], eta_d_dot[6], eta_d_ddot[6];
  six_columns<kShuffle>(r.eta, eta);
  six_columns<kShuffle>(r.nu, nu);
  six_columns<kShuffle>(r.eta_d, eta_d);
  six_columns<kShuffle>(r.eta_d_dot, eta_d_dot);
  six_columns<kShuffle>(r.eta_d_ddot, eta_d_ddot);
  const AttitudeOf<Lanes> a = lane_moves::attitude_columns<kShuffle>(r.attitude);
  Lanes eta_e[6], omega_e[6], Theta_e[6], j_nu[6], theta[6];
  for (int i = 0; i < 6; ++i) eta_e[i] = eta[i] - eta_d[i];  // pose_error
  for (int i = kPhi; i <= kPsi; ++i) {
    const auto in_range = (eta_e[i] > -kPi) & (eta_e[i] <= kPi);
    for (int l = 0; l < kRunLanes; ++l)
      if (!in_range[l]) eta_e[i][l] = wrap_to_pi(eta_e[i][l]);
  }
  dynamics::J_times(shape, c, a, nu, j_nu);
  dynamics::theta(shape, c, a, nu, theta);
  for (int i = 0; i < 6; ++i) {
    omega_e[i] = j_nu[i] - eta_d_dot[i];
    Theta_e[i] = theta[i] - eta_d_ddot[i];
  }
  six_rows<kShuffle>(eta_e, r.eta_e, keep);
  six_rows<kShuffle>(omega_e, r.omega_e, keep);
  six_rows<kShuffle>(Theta_e, r.Theta_e, keep);
}

void errors_in_lanes_sse2(const VehicleShape& shape, const VehicleConstants<Lanes>& c,
                          const ErrorRows& r, const bool (&keep)[kRunLanes]) {
  errors_in_lanes<false>(shape, c, r, keep);
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void errors_in_lanes_avx2(const VehicleShape& shape,
                                                          const VehicleConstants<Lanes>& c,
                                                          const ErrorRows& r,
                                                          const bool (&keep)[kRunLanes]) {
  errors_in_lanes<true>(shape, c, r, keep);
}
#endif

}  // namespace

bool TrackingErrorLanes::can_share(const std::vector<const VehicleModel*>& models) {
  if (models.empty() || models.size() > static_cast<size_t>(kRunLanes)) return false;
  for (const VehicleModel* m : models)
    if (!(m->shape() == models[0]->shape())) return false;
  return true;
}

void TrackingErrorLanes::set_model(int lane, const VehicleModel& model) {
  if (lane < 0 || lane >= kRunLanes) throw std::invalid_argument("TrackingErrorLanes: no lane");
  if (lane > 0 && !(model.shape() == shape_))
    throw std::invalid_argument("TrackingErrorLanes: the model is not of lane 0's shape");
  shape_ = model.shape();
  lane_moves::set_lane(c_, lane, model.constants());
}

void TrackingErrorLanes::compute(ControlPeriod (&p)[kRunLanes],
                                 const bool (&active)[kRunLanes]) const {
  const int first = lane_moves::first_active(active);
  if (first < 0) return;
  ErrorRows r;
  for (int l = 0; l < kRunLanes; ++l) {
    TrackingError& e = p[active[l] ? l : first].e;  // a spare lane computes a copy
    r.eta[l] = e.eta.data();
    r.nu[l] = e.nu.data();
    r.attitude[l] = &e.attitude.sphi;
    r.eta_d[l] = e.reference.eta_d.data();
    r.eta_d_dot[l] = e.reference.eta_d_dot.data();
    r.eta_d_ddot[l] = e.reference.eta_d_ddot.data();
    r.eta_e[l] = p[l].e.eta_e.data();
    r.omega_e[l] = p[l].e.omega_e.data();
    r.Theta_e[l] = p[l].e.Theta_e.data();
  }
#if defined(__x86_64__)
  if (widest_ && processor_has_avx2()) {
    errors_in_lanes_avx2(shape_, c_, r, active);
    return;
  }
#endif
  errors_in_lanes_sse2(shape_, c_, r, active);
}

}  // namespace uuvtrack
