#include "uuvtrack/control/tracking_error.h"

namespace uuvtrack {

Vec6 pose_error(const Vec6& eta, const Vec6& eta_d) {
  Vec6 e = eta - eta_d;
  for (int i = kPhi; i <= kPsi; ++i) e[i] = wrap_to_pi(e[i]);
  return e;
}

TrackingError tracking_error(const VehicleModel& model, double t, const Vec6& eta,
                             const Attitude& attitude, const Vec6& nu,
                             const ReferenceSample& reference) {
  TrackingError e;
  set_tracking_error(e, model, t, eta, attitude, nu, reference);
  return e;
}

void set_tracking_error_inputs(TrackingError& e, const VehicleModel& model, double t,
                               const Vec6& eta, const Attitude& attitude, const Vec6& nu,
                               const ReferenceSample& reference) {
  e.model = &model;
  e.dofs = model.dofs();
  e.t = t;
  e.eta = eta;
  e.nu = nu;
  e.attitude = attitude;
  e.reference = reference;
}

void set_tracking_error(TrackingError& e, const VehicleModel& model, double t, const Vec6& eta,
                        const Attitude& attitude, const Vec6& nu,
                        const ReferenceSample& reference) {
  set_tracking_error_inputs(e, model, t, eta, attitude, nu, reference);
  e.eta_e = pose_error(eta, reference.eta_d);
  e.omega_e = model.J_times(attitude, nu) - reference.eta_d_dot;
  e.Theta_e = model.Theta(attitude, nu) - reference.eta_d_ddot;
}

ReferenceSample model_reference_sample(const VehicleModel& model, const Vec6& eta_d,
                                       const Attitude& attitude_d, const Vec6& nu_d,
                                       const Vec6& tau_d) {
  ReferenceSample r;
  r.eta_d = eta_d;
  r.eta_d_dot = model.J_times(attitude_d, nu_d);
  r.eta_d_ddot =
      model.J_times(attitude_d, model.M_inv_times(tau_d)) + model.Theta(attitude_d, nu_d);
  return r;
}

}  // namespace uuvtrack
