#pragma once
/// The tracking error system of Eqs. 12-15, generalised to any reference that gives eta_d,
/// eta_d_dot and eta_d_ddot, and to Fossen's 6-DOF model in a DOF set:
///   eta_e = eta - eta_d (angles wrapped to (-pi, pi]),  omega_e = J(eta) nu - eta_d_dot,
///   omega_e_dot = J(eta) M^-1 tau + delta + Theta_e,  Theta_e = Theta(eta, nu) - eta_d_ddot.
/// J, M and Theta are the controller's own nominal model, not the plant's.

#include "uuvtrack/reference/trajectory.h"
#include "uuvtrack/core/types.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack {

/// The error system's state and input map at one instant: what every controller works on.
/// Vectors are 6-vectors; components outside `dofs` are zero.
struct TrackingError {
  const VehicleModel* model = nullptr;  ///< the controller's nominal model (J M^-1)
  DofSet dofs = DofSet::all();          ///< the DOFs controlled
  double t = 0;                         ///< time, s
  Vec6 eta = Vec6::Zero();              ///< measured pose, m and rad
  Vec6 nu = Vec6::Zero();               ///< measured velocity, m/s and rad/s
  Attitude attitude;                    ///< sin and cos of eta's angles
  ReferenceSample reference;            ///< eta_d and its derivatives
  Vec6 eta_e = Vec6::Zero();            ///< eta - eta_d, m and rad (angles wrapped)
  Vec6 omega_e = Vec6::Zero();          ///< J(eta) nu - eta_d_dot, m/s and rad/s (Eq. 12)
  Vec6 Theta_e = Vec6::Zero();          ///< drift of Eq. 15, m/s^2 and rad/s^2

  /// J(eta) M^-1 tau: the inertial acceleration a force tau produces.
  Vec6 acceleration_of(const Vec6& tau) const {
    return model->J_times(attitude, model->M_inv_times(tau));
  }
  /// M J(eta)^-1 a: the force that produces inertial acceleration a (inverse of the above).
  Vec6 force_for(const Vec6& a) const { return model->M_times(model->J_inv_times(attitude, a)); }
};

/// eta - eta_d with the angles wrapped to (-pi, pi], on the DOF set.
Vec6 pose_error(const Vec6& eta, const Vec6& eta_d);

/// Eqs. 12-15 with the paper's J(eta_e) typo corrected to J(eta), for the measured state
/// (eta, nu) whose attitude is `attitude`, against the reference sample, in `model`.
TrackingError tracking_error(const VehicleModel& model, double t, const Vec6& eta,
                             const Attitude& attitude, const Vec6& nu,
                             const ReferenceSample& reference);
/// The same written into `e` (the simulation's hot path, which keeps it without a copy).
void set_tracking_error(TrackingError& e, const VehicleModel& model, double t, const Vec6& eta,
                        const Attitude& attitude, const Vec6& nu,
                        const ReferenceSample& reference);
/// Only its inputs (model, dofs, t, eta, nu, attitude, reference), without eta_e, omega_e and
/// Theta_e: for runs whose errors are computed together (tracking_error_lanes.h).
void set_tracking_error_inputs(TrackingError& e, const VehicleModel& model, double t,
                               const Vec6& eta, const Attitude& attitude, const Vec6& nu,
                               const ReferenceSample& reference);
inline TrackingError tracking_error(const VehicleModel& model, double t, const Vec6& eta,
                                    const Vec6& nu, const ReferenceSample& reference) {
  return tracking_error(model, t, eta, Attitude(eta), nu, reference);
}

/// The sample of the Eq. 11 reference: the state (eta_d, nu_d) of `model` driven by tau_d.
/// eta_d_dot = J(eta_d) nu_d, eta_d_ddot = J(eta_d) M^-1 tau_d + Theta(eta_d, nu_d).
ReferenceSample model_reference_sample(const VehicleModel& model, const Vec6& eta_d,
                                       const Attitude& attitude_d, const Vec6& nu_d,
                                       const Vec6& tau_d);

/// Right-hand side of Eq. 15 (for tests): omega_e_dot given the applied tau and delta.
inline Vec6 omega_e_dot(const TrackingError& e, const Vec6& tau, const Vec6& delta) {
  return e.acceleration_of(tau) + delta + e.Theta_e;
}

}  // namespace uuvtrack
