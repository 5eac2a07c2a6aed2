#pragma once
/// The tracking error system of Eqs. 12-15:
///   eta_e_dot = omega_e,  omega_e_dot = J(eta) M^-1 tau + delta + Theta_e.

#include "uuvtrack/types.h"
#include "uuvtrack/vehicle_model.h"

namespace uuvtrack {

/// The error system's state and input map at one instant: what every controller works on.
struct TrackingError {
  Vec5 eta = Vec5::Zero();      ///< actual pose (J(eta) is the input matrix's kinematic part)
  Attitude attitude;            ///< sin and cos of eta's pitch and yaw
  Vec5 eta_e = Vec5::Zero();    ///< eta - eta_d, m and rad
  Vec5 omega_e = Vec5::Zero();  ///< J(eta) nu - J(eta_d) nu_d, m/s and rad/s (Eq. 12)
  Vec5 Theta_e = Vec5::Zero();  ///< drift of Eq. 15, m/s^2 and rad/s^2
  Vec5 M_diagonal = Vec5::Ones();

  /// J(eta) M^-1 tau: the inertial acceleration a force tau produces.
  Vec5 acceleration_of(const Vec5& tau) const {
    return J_times(attitude, tau.cwiseQuotient(M_diagonal));
  }
  /// M J(eta)^-1 a: the force that produces inertial acceleration a (inverse of the above).
  Vec5 force_for(const Vec5& a) const { return M_diagonal.cwiseProduct(J_inv_times(attitude, a)); }
};

/// Eqs. 12-15 with the paper's J(eta_e) typo corrected to J(eta):
/// Theta_e = -J(eta_d) M^-1 tau_d + Theta(eta, nu) - Theta(eta_d, nu_d).
TrackingError tracking_error(const VehicleModel& model, const Vec5& eta, const Vec5& nu,
                             const Vec5& eta_d, const Vec5& nu_d, const Vec5& tau_d);

/// The same, with the attitudes of eta and eta_d already computed (hot path).
TrackingError tracking_error(const VehicleModel& model, const Vec5& eta, const Attitude& attitude,
                             const Vec5& nu, const Vec5& eta_d, const Attitude& attitude_d,
                             const Vec5& nu_d, const Vec5& tau_d);

/// Right-hand side of Eq. 15 (for tests): omega_e_dot given the applied tau and delta.
inline Vec5 omega_e_dot(const TrackingError& e, const Vec5& tau, const Vec5& delta) {
  return e.acceleration_of(tau) + delta + e.Theta_e;
}

}  // namespace uuvtrack
