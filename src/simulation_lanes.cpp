#include "uuvtrack/simulation_lanes.h"

#include <map>

#include "uuvtrack/plant_lanes.h"

namespace uuvtrack {

namespace {

/// Steps a group of at most kRunLanes runs of one plant step h until all have ended.
void run_group(const std::vector<Simulation*>& group, double h) {
  PlantLanes lanes;
  bool active[kRunLanes] = {};
  const int n = static_cast<int>(group.size());
  for (int l = 0; l < kRunLanes; ++l) {
    Simulation* s = group[static_cast<size_t>(l < n ? l : 0)];
    lanes.set_vehicle(l, s->plant());  // a spare lane computes a copy of lane 0
    active[l] = l < n && !s->finished();
  }
  ControlPeriod period[kRunLanes];
  PlantStepInputs in[kRunLanes];
  Vec12 x_next[kRunLanes];
  for (;;) {
    int first = -1;
    for (int l = 0; l < kRunLanes; ++l) {
      if (!active[l]) continue;
      Simulation& s = *group[static_cast<size_t>(l)];
      ControlPeriod& p = period[l];
      s.begin_control(p);
      p.tau_cmd = s.controller().compute(p.e);
      s.actuate(p);
      s.controller().applied(p.e, p.tau, s.control_period_s());
      s.begin_plant_step(p, in[l]);
      if (first < 0) first = l;
    }
    if (first < 0) return;
    for (int l = 0; l < kRunLanes; ++l)
      if (!active[l]) in[l] = in[first];  // finite inputs: an ended run's may not be
    lanes.rk4_step(in, h, x_next);
    for (int l = 0; l < kRunLanes; ++l)
      if (active[l])
        active[l] = group[static_cast<size_t>(l)]->end_period(x_next[l]);
  }
}

}  // namespace

void run_in_lanes(const std::vector<Simulation*>& runs) {
  std::map<double, std::vector<Simulation*>> by_step;  // runs in lanes, by plant step
  for (Simulation* s : runs) {
    if (s->finished()) continue;
    if (!s->plant_steps_in_lanes()) {
      while (s->step()) {
      }
      continue;
    }
    std::vector<Simulation*>& waiting = by_step[s->plant_step_s()];
    waiting.push_back(s);
    if (waiting.size() == static_cast<size_t>(kRunLanes)) {
      run_group(waiting, s->plant_step_s());
      waiting.clear();
    }
  }
  for (const auto& [h, waiting] : by_step)
    if (!waiting.empty()) run_group(waiting, h);
}

}  // namespace uuvtrack
