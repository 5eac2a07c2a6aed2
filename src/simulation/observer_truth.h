#pragma once
/// The observer's truth: the lumped disturbance a controller's disturbance observer should
/// see. The error system (tracking_error.h) is omega_e_dot = J M^-1 tau + delta + Theta_e in the
/// controller's own model; whatever the plant does beyond that model is, to the observer,
/// disturbance:
///   delta_true = d/dt(J(eta) nu) - J(eta) M^-1 tau - Theta(eta, nu)     (the controller's M, Theta)
///              = J(eta) (nu_dot_plant - nu_dot_model(tau, delta = 0)),
/// the J_dot nu terms cancelling (the kinematics are the same). nu_dot_plant is the truth's
/// acceleration under the applied force, the scenario's delta, the current and the waves.
/// With the plant as the controller's model and nothing but delta acting, delta_true = delta
/// (to rounding). Private to the library.

#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack::detail {

/// delta_true at one instant: the state (attitude, nu), the applied force tau (N, N m), the
/// scenario's delta (m/s^2, rad/s^2) and the plant's acceleration nu_dot_plant (body frame).
inline Vec6 observer_truth(const VehicleModel& model, const Attitude& attitude, const Vec6& nu,
                           const Vec6& tau, const Vec6& nu_dot_plant) {
  return model.J_times(attitude, nu_dot_plant - model.nu_dot(attitude, nu, tau, Vec6::Zero()));
}

/// Whether two vehicles have the same dynamics (mass, inertia, centres, added mass, damping,
/// weight and buoyancy, DOF set): then, with nothing but delta acting, delta_true is delta.
inline bool same_dynamics(const VehicleParameters& a, const VehicleParameters& b) {
  return a.dofs == b.dofs && a.m == b.m && a.r_G == b.r_G && a.r_B == b.r_B && a.I_o == b.I_o &&
         a.M_A == b.M_A && a.D_L == b.D_L && a.D_quadratic == b.D_quadratic && a.W == b.W &&
         a.B == b.B;
}

}  // namespace uuvtrack::detail
