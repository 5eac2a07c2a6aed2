#pragma once
/// Pieces of the loop shared by the simulation and by the precomputed shared inputs
/// (shared_inputs.h), so that both give the same bits: a trajectory's masked sample, the times
/// of a plant step, and the times at which a run takes the disturbance. Internal to the library.

#include "uuvtrack/core/types.h"
#include "uuvtrack/reference/trajectory.h"

namespace uuvtrack::detail {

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
