#pragma once
/// The right-hand sides the loop integrates and one RK4 step of the Eq. 11 reference: shared
/// by the vehicle model, the simulation and the precomputed shared inputs
/// (simulation/shared_inputs.h), so that all give the same bits. Internal to the library.

#include <cstddef>

#include "uuvtrack/core/rk4.h"
#include "uuvtrack/core/signal.h"
#include "uuvtrack/model/vehicle_model.h"

namespace uuvtrack::detail {

inline Vec12 stack(const Vec6& a, const Vec6& b) {
  Vec12 x;
  x << a, b;
  return x;
}

/// The vehicle's kinematics and kinetics with tau held: [eta_dot; nu_dot]. Used for the plant
/// (with delta) and for the Eq. 11 reference (delta = 0). `base` is the attitude at the step's
/// start pose eta_base (RK stages are near it).
inline Vec12 vehicle_rhs(const VehicleModel& model, const Attitude& base, const Vec6& eta_base,
                         const Vec12& x, const Vec6& tau, const Vec6& delta) {
  const Attitude a(base, eta_base, x.head<6>());
  return model.state_derivative(a, x.tail<6>(), tau, delta);
}

/// The same in an ocean current of NED velocity v_c: C_A and D see nu_r = nu - nu_c with
/// nu_c = [R(Theta)^T v_c; 0] at the stage's attitude (VehicleModel::nu_dot with nu_r).
inline Vec12 vehicle_rhs_in_current(const VehicleModel& model, const Attitude& base,
                                    const Vec12& x_base, const Vec12& x, const Vec6& tau,
                                    const Vec6& delta, const Vec6& v_c_ned) {
  const Vec6 eta = x.head<6>(), nu = x.tail<6>();
  const Attitude a(base, x_base.head<6>(), eta);
  const Vec6 nu_r = nu - model.J_inv_times(a, v_c_ned);  // R^T v_c on the DOF set
  return stack(model.J_times(a, nu), model.nu_dot(a, nu, nu_r, tau, delta));
}

/// One plant step h of the Eq. 11 reference state x_d = [eta_d; nu_d] of `model`, tau_d taken
/// at the step's start (`tau_d_now`), middle (t_mid) and end (t_next); `tau_d_now` becomes
/// tau_d(t_next). `mask` zeroes the components outside the DOF set.
inline void eq11_reference_step(const VehicleModel& model, const VectorSignal& tau_d,
                                const Vec6& mask, double h, double t_mid, double t_next,
                                Vec12& x_d, Vec6& tau_d_now) {
  const Vec6 eta_d_start = x_d.head<6>();
  const Attitude attitude_d(eta_d_start);
  const auto rhs = [&](const Vec12& x, const Vec6& tau) {
    return vehicle_rhs(model, attitude_d, eta_d_start, x, tau, Vec6::Zero());
  };
  const Vec6 tau_d_mid = tau_d(t_mid).cwiseProduct(mask);
  const Vec6 tau_d_end = tau_d(t_next).cwiseProduct(mask);
  x_d = rk4_step_with_input(rhs, x_d, h, tau_d_now, tau_d_mid, tau_d_end);
  tau_d_now = tau_d_end;
}

}  // namespace uuvtrack::detail
