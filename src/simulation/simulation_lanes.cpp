#include "simulation/simulation_lanes.h"

#include <map>
#include <stdexcept>
#include <utility>

#include "model/lane_moves.h"
#include "simulation/observer_truth_lanes.h"
#include "simulation/oscillator_lanes.h"
#include "simulation/plant_lanes.h"
#include "simulation/tracking_error_lanes.h"
#include "model/vehicle_rhs.h"
#include "simulation/loop_times.h"

namespace uuvtrack {

namespace {

/// Steps a group of at most kRunLanes runs of one plant step h until all have ended.
void run_group(const std::vector<SimulationLoop*>& group, double h) {
  PlantLanes lanes;
  bool active[kRunLanes] = {};
  const int n = static_cast<int>(group.size());
  std::vector<Controller*> controllers;
  for (int l = 0; l < kRunLanes; ++l) {
    SimulationLoop* s = group[static_cast<size_t>(l < n ? l : 0)];
    lanes.set_vehicle(l, s->plant());  // a spare lane computes a copy of lane 0
    active[l] = l < n && !s->finished();
    if (l < n) controllers.push_back(&s->controller());
    // In lanes a control period is one plant step, h for the whole group.
    if (s->control_period_s() != group[0]->control_period_s())
      throw std::logic_error("run_in_lanes: a group's runs of different control periods");
  }
  // The tracking errors in lanes when the controllers' models are all of the paper's kind.
  std::vector<const VehicleModel*> models;
  for (int l = 0; l < n; ++l) models.push_back(&group[static_cast<size_t>(l)]->nominal());
  const bool errors_in_lanes = TrackingErrorLanes::can_share(models);
  TrackingErrorLanes errors;
  if (errors_in_lanes)
    for (int l = 0; l < kRunLanes; ++l)
      errors.set_model(l, *models[static_cast<size_t>(l < n ? l : 0)]);
  // The controllers' laws in their batched form where the law has one (with the tracking
  // errors in lanes), else one by one.
  const std::unique_ptr<ControllerBatch> law =
      errors_in_lanes ? controllers[0]->batch(controllers, models) : one_by_one(controllers);
  const double period_s = group[0]->control_period_s();
  // The disturbances in lanes when they come from the same oscillators with the same terms.
  std::vector<const OscillatorDisturbance*> disturbances;
  for (int l = 0; l < n; ++l)
    if (const OscillatorDisturbance* d = group[static_cast<size_t>(l)]->disturbance_oscillators())
      disturbances.push_back(d);
  const bool disturbance_in_lanes = disturbances.size() == static_cast<size_t>(n) &&
                                    OscillatorLanes::can_share(disturbances);
  OscillatorLanes oscillators;
  if (disturbance_in_lanes)
    for (int l = 0; l < kRunLanes; ++l)
      oscillators.set_disturbance(l, *disturbances[l < n ? l : 0]);
  // The observers' truths in lanes (a study whose plants are not the controllers' model needs
  // them at every period).
  std::vector<const VehicleModel*> plants;
  for (int l = 0; l < n; ++l) plants.push_back(&group[static_cast<size_t>(l)]->plant());
  const bool truths_in_lanes = ObserverTruthLanes::can_share(plants, models);
  ObserverTruthLanes truths;
  if (truths_in_lanes)
    for (int l = 0; l < kRunLanes; ++l)
      truths.set_run(l, *plants[static_cast<size_t>(l < n ? l : 0)],
                     *models[static_cast<size_t>(l < n ? l : 0)]);
  Vec6 delta_true[kRunLanes];
  Vec6 delta_mid[kRunLanes], delta_end[kRunLanes];
  ControlPeriod period[kRunLanes];
  PlantStepInputs in[kRunLanes];
  Vec12 x_next[kRunLanes];
  // The law's slots: lane l's tracking error, commanded and applied forces.
  const TrackingError* errors_of[kRunLanes];
  Vec6* tau_cmd_of[kRunLanes];
  const Vec6* tau_of[kRunLanes];
  for (int l = 0; l < kRunLanes; ++l) {
    errors_of[l] = &period[l].e;
    tau_cmd_of[l] = &period[l].tau_cmd;
    tau_of[l] = &period[l].tau;
  }
  const size_t slots = static_cast<size_t>(n);
  const std::span<const bool> law_slots(active, slots);
  const auto each_active = [&](auto&& f) {
    for (int l = 0; l < kRunLanes; ++l)
      if (active[l]) f(*group[static_cast<size_t>(l)], period[l]);
  };
  for (;;) {
    const int first = lane_moves::first_active(active);
    if (first < 0) return;
    each_active([&](SimulationLoop& s, ControlPeriod& p) { s.begin_control(p, errors_in_lanes); });
    if (errors_in_lanes) errors.compute(period, active);
    law->compute(std::span(errors_of).first(slots), std::span(tau_cmd_of).first(slots), law_slots);
    each_active([](SimulationLoop& s, ControlPeriod& p) { s.apply_force(p); });
    bool truth_needed[kRunLanes];
    for (int l = 0; l < kRunLanes; ++l)
      truth_needed[l] = truths_in_lanes && active[l] &&
                        group[static_cast<size_t>(l)]->needs_observer_truth();
    int truth_from[kRunLanes];  // a lane nobody reads computes a needing lane's (finite) inputs
    if (lane_moves::lane_sources(truth_needed, truth_from) >= 0) {
      ObserverTruthInputs truth_inputs[kRunLanes];
      for (int l = 0; l < kRunLanes; ++l)
        truth_inputs[l] = group[static_cast<size_t>(truth_from[l])]->observer_truth_inputs(
            period[truth_from[l]]);
      truths.compute(truth_inputs, delta_true);
    }
    for (int l = 0; l < kRunLanes; ++l)
      if (active[l]) {
        SimulationLoop& s = *group[static_cast<size_t>(l)];
        s.record(period[l], truth_needed[l] ? delta_true[l] : s.observer_truth(period[l]));
      }
    law->applied(std::span(errors_of).first(slots), std::span(tau_of).first(slots), law_slots,
                 period_s);
    // The plant step's delta at its middle and end: in lanes when every active run is at the
    // same instant (runs in lanes step together from their start), else by each run.
    bool deltas_given = disturbance_in_lanes;
    const long k = group[static_cast<size_t>(first)]->control_step();
    for (int l = 0; l < kRunLanes; ++l)
      deltas_given =
          deltas_given && (!active[l] || group[static_cast<size_t>(l)]->control_step() == k);
    if (deltas_given) {
      const detail::PlantStepTimes times = detail::plant_step_times(k, 0, 1, period_s, h);
      oscillators.at(static_cast<size_t>(2 * k + 1), times.mid, active, delta_mid);
      oscillators.at(static_cast<size_t>(2 * k + 2), times.end, active, delta_end);
      for (int l = 0; l < kRunLanes; ++l)
        in[l].delta_mid = delta_mid[l], in[l].delta_end = delta_end[l];
    }
    for (int l = 0; l < kRunLanes; ++l)
      if (active[l])
        group[static_cast<size_t>(l)]->begin_plant_step(period[l], in[l], deltas_given);
    // An ended run's lane computes a copy of the first active one's: its own inputs may not
    // be finite.
    const PlantStepInputs* lane_inputs[kRunLanes];
    for (int l = 0; l < kRunLanes; ++l) lane_inputs[l] = &in[active[l] ? l : first];
    lanes.rk4_step(lane_inputs, h, x_next);
    for (int l = 0; l < kRunLanes; ++l)
      if (active[l]) active[l] = group[static_cast<size_t>(l)]->end_period(x_next[l]);
  }
}

}  // namespace

void run_in_lanes(const std::vector<SimulationLoop*>& runs) {
  // Runs in lanes, by plant step and by their plants' shape (the lanes take one shape's
  // branches).
  std::map<std::pair<double, unsigned>, std::vector<SimulationLoop*>> by_step;
  for (SimulationLoop* s : runs) {
    if (s->finished()) continue;
    if (!s->plant_steps_in_lanes()) {
      while (s->step()) {
      }
      continue;
    }
    const VehicleShape& shape = s->plant().shape();
    const unsigned shape_key = (shape.dof_bits << 3) | (shape.diagonal ? 1u : 0u) |
                               (shape.roll_held ? 2u : 0u) | (shape.output_mask_needed ? 4u : 0u);
    std::vector<SimulationLoop*>& waiting = by_step[{s->plant_step_s(), shape_key}];
    waiting.push_back(s);
    if (waiting.size() == static_cast<size_t>(kRunLanes)) {
      run_group(waiting, s->plant_step_s());
      waiting.clear();
    }
  }
  for (const auto& [key, waiting] : by_step)
    if (!waiting.empty()) run_group(waiting, key.first);
}

}  // namespace uuvtrack
