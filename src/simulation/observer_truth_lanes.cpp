#include "simulation/observer_truth_lanes.h"

#include <stdexcept>

#include "core/cpu_features.h"
#include "model/lane_moves.h"

namespace uuvtrack {

namespace {

using Lanes = RunLanes;

template <bool kShuffle>
[[gnu::always_inline]] inline void truth_lanes(const VehicleShape& plant_shape_given,
                                               const VehicleConstants<Lanes>& plant,
                                               const VehicleShape& model_shape_given,
                                               const VehicleConstants<Lanes>& model,
                                               const ObserverTruthInputs (&in)[kRunLanes],
                                               Vec6 (&out)[kRunLanes]) {
  // Local copies: no store can change their branches.
  const VehicleShape plant_shape = plant_shape_given, model_shape = model_shape_given;
  const double* const attitude_rows[kRunLanes] = {&in[0].attitude->sphi, &in[1].attitude->sphi,
                                                  &in[2].attitude->sphi, &in[3].attitude->sphi};
  const double* const nu_rows[kRunLanes] = {in[0].nu, in[1].nu, in[2].nu, in[3].nu};
  const double* const tau_rows[kRunLanes] = {in[0].tau, in[1].tau, in[2].tau, in[3].tau};
  const double* const delta_rows[kRunLanes] = {in[0].delta, in[1].delta, in[2].delta,
                                               in[3].delta};
  const AttitudeOf<Lanes> a = lane_moves::attitude_columns<kShuffle>(attitude_rows);
  Lanes nu[6], tau[6], delta[6];
  lane_moves::six_columns<kShuffle>(nu_rows, nu);
  lane_moves::six_columns<kShuffle>(tau_rows, tau);
  lane_moves::six_columns<kShuffle>(delta_rows, delta);
  const Lanes zero[6] = {};
  Lanes acc_plant[6], acc_model[6], difference[6], truth[6];
  dynamics::nu_dot(plant_shape, plant, a, nu, tau, delta, acc_plant);
  dynamics::nu_dot(model_shape, model, a, nu, tau, zero, acc_model);
  for (int i = 0; i < 6; ++i) difference[i] = acc_plant[i] - acc_model[i];
  dynamics::J_times(model_shape, model, a, difference, truth);
  double* const out_rows[kRunLanes] = {out[0].data(), out[1].data(), out[2].data(),
                                       out[3].data()};
  const bool every_lane[kRunLanes] = {true, true, true, true};
  lane_moves::six_rows<kShuffle>(truth, out_rows, every_lane);
}

void truth_lanes_sse2(const VehicleShape& plant_shape, const VehicleConstants<Lanes>& plant,
                      const VehicleShape& model_shape, const VehicleConstants<Lanes>& model,
                      const ObserverTruthInputs (&in)[kRunLanes], Vec6 (&out)[kRunLanes]) {
  truth_lanes<false>(plant_shape, plant, model_shape, model, in, out);
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void truth_lanes_avx2(
    const VehicleShape& plant_shape, const VehicleConstants<Lanes>& plant,
    const VehicleShape& model_shape, const VehicleConstants<Lanes>& model,
    const ObserverTruthInputs (&in)[kRunLanes], Vec6 (&out)[kRunLanes]) {
  truth_lanes<true>(plant_shape, plant, model_shape, model, in, out);
}
#endif

bool one_shape(const std::vector<const VehicleModel*>& models) {
  for (const VehicleModel* m : models)
    if (!(m->shape() == models[0]->shape())) return false;
  return true;
}

}  // namespace

bool ObserverTruthLanes::can_share(const std::vector<const VehicleModel*>& plants,
                                   const std::vector<const VehicleModel*>& models) {
  if (plants.empty() || plants.size() > static_cast<size_t>(kRunLanes) ||
      models.size() != plants.size())
    return false;
  return one_shape(plants) && one_shape(models);
}

void ObserverTruthLanes::set_run(int lane, const VehicleModel& plant, const VehicleModel& model) {
  if (lane < 0 || lane >= kRunLanes) throw std::invalid_argument("ObserverTruthLanes: no lane");
  if (shapes_set_ && (!(plant.shape() == plant_shape_) || !(model.shape() == model_shape_)))
    throw std::invalid_argument(
        "ObserverTruthLanes: a plant or model of another shape than the other lanes'");
  plant_shape_ = plant.shape();
  model_shape_ = model.shape();
  shapes_set_ = true;
  lane_moves::set_lane(plant_, lane, plant.constants());
  lane_moves::set_lane(model_, lane, model.constants());
}

void ObserverTruthLanes::compute(const ObserverTruthInputs (&in)[kRunLanes],
                                 Vec6 (&out)[kRunLanes]) const {
#if defined(__x86_64__)
  if (widest_ && processor_has_avx2()) {
    truth_lanes_avx2(plant_shape_, plant_, model_shape_, model_, in, out);
    return;
  }
#endif
  truth_lanes_sse2(plant_shape_, plant_, model_shape_, model_, in, out);
}

}  // namespace uuvtrack
