#pragma once
/// The right-hand sides the loop integrates, one RK4 step of the Eq. 11 reference and a
/// trajectory's masked sample: shared
/// by the simulation and by the precomputed shared inputs (shared_inputs.h), so that both give
/// the same bits. Internal to the library.

#include <cstddef>

#include "uuvtrack/rk4.h"
#include "uuvtrack/signal.h"
#include "uuvtrack/trajectory.h"
#include "uuvtrack/vehicle_model.h"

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

/// A geometric reference's sample at time t with the components outside the DOF set zeroed.
inline ReferenceSample masked_sample(const Trajectory& trajectory, double t, const Vec6& mask) {
  ReferenceSample r = trajectory.at(t);
  r.eta_d = r.eta_d.cwiseProduct(mask);
  r.eta_d_dot = r.eta_d_dot.cwiseProduct(mask);
  r.eta_d_ddot = r.eta_d_ddot.cwiseProduct(mask);
  return r;
}

/// The times of plant step j (0 <= j < substeps) of control period k: its start, middle and
/// end, computed as the loop always has (the end of the last step is (k + 1) T exactly).
struct PlantStepTimes {
  double start, mid, end;  // s
};
inline PlantStepTimes plant_step_times(long k, int j, int substeps, double period, double h) {
  const double start = static_cast<double>(k) * period + j * h;
  return {start, start + 0.5 * h,
          j + 1 == substeps ? static_cast<double>(k + 1) * period : start + h};
}

/// Calls f(n, t) for every time a run takes the disturbance, in order: n = 0 at t = 0, then
/// n = 2 m + 1 and 2 m + 2 at the middle and end of plant step m (SharedDisturbance's index),
/// for K control periods of S plant steps, period T and plant step h (s).
template <typename F>
void for_each_disturbance_time(long K, int S, double T, double h, const F& f) {
  f(std::size_t{0}, 0.0);
  for (long k = 0; k < K; ++k)
    for (int j = 0; j < S; ++j) {
      const PlantStepTimes t = plant_step_times(k, j, S, T, h);
      const std::size_t m = static_cast<std::size_t>(k) * static_cast<std::size_t>(S) +
                            static_cast<std::size_t>(j);
      f(2 * m + 1, t.mid);
      f(2 * m + 2, t.end);
    }
}

}  // namespace uuvtrack::detail
