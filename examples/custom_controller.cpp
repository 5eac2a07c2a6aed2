// A worked example: your own controller in C++, registered at run time and used exactly like
// the built-in ones (scenario gains checked by their rules, metrics, CSV, tuning).
//
// Build: cmake --build build --target custom_controller_example
// Run:   build/custom_controller_example OUT_DIR      (then: uuvtrack's figures, if wanted,
//        /usr/bin/python3 -m uuvtrack.render OUT_DIR with PYTHONPATH=build/python)
//
// The controller: computed torque with a saturated PD, a "speed-limited" approach to the
// reference (Fossen 2021, Sec. 15.3 discusses saturating the pose loop):
//   a_i = -Theta_e_i - kd_i (omega_e_i + sat(kp_i / kd_i eta_e_i, v_max_i)),  tau = M J^-1 a.
// Far from the reference the vehicle closes in at v_max; near it the law is the PD
// a = -Theta_e - kd omega_e - kp eta_e.
//
// To make it built in instead: put the class and its ControllerType function in
// include/uuvtrack/<name>.h + src/<name>.cpp and add one line to the list in
// src/control/controller_registry.cpp. Nothing else changes: the loader, metrics.json, `tune` and
// `compare` read its gains from the registry.

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/control/controller_registry.h"
#include "uuvtrack/io/results_writer.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"
#include "uuvtrack/study/tuner.h"

namespace {

using namespace uuvtrack;

class SaturatedPd final : public Controller {
 public:
  SaturatedPd(const Vec6& kp, const Vec6& kd, const Vec6& v_max)
      : kp_(kp), kd_(kd), v_max_(v_max) {}
  void reset() override { s_.setZero(); }
  Vec6 compute(const TrackingError& e) override {
    Vec6 a = Vec6::Zero();
    for (int i : e.dofs) {
      const double v_cmd = std::clamp(kp_[i] / kd_[i] * e.eta_e[i], -v_max_[i], v_max_[i]);
      s_[i] = e.omega_e[i] + v_cmd;  // logged as s_*: the velocity-loop error
      a[i] = -e.Theta_e[i] - kd_[i] * s_[i];
    }
    return e.force_for(a);
  }

 private:
  Vec6 kp_, kd_, v_max_;
};

ControllerType saturated_pd_type() {
  return {"saturated-pd",
          "computed torque with a speed-limited PD (examples/custom_controller.cpp)",
          {{"saturated-pd",
            {{"kp", GainRule::kPositive, 3.0, "1/s^2", 0.05, 50, "", "proportional gain"},
             {"kd", GainRule::kPositive, 3.0, "1/s", 0.05, 50, "", "derivative gain"},
             {"v_max", GainRule::kPositive, 0.5, "m/s and rad/s", 0.01, 5, "",
              "largest approach speed"}}}},
          [](const GainValues& g) {
            return std::make_unique<SaturatedPd>(g.at("saturated-pd", "kp"),
                                                 g.at("saturated-pd", "kd"),
                                                 g.at("saturated-pd", "v_max"));
          },
          nullptr};
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : "custom-controller-out";
  register_controller(saturated_pd_type());  // the one registration line

  // The paper's condition 1 with the new controller beside FDO-NTSMC.
  std::string text(*builtin_file("scenarios/paper/condition1.yaml"));
  text = text.substr(0, text.find("controllers:")) +
         "controllers:\n"
         "  fdo-ntsmc: {}\n"
         "  mine: {type: saturated-pd, saturated-pd: {kp: 4, kd: 4, v_max: 0.3}}\n";
  const Scenario s =
      load_scenario_text(text, "condition1 + mine", "scenarios/paper", builtin_file_reader());

  std::vector<RunResult> results;
  for (const ControllerConfig& c : s.controllers) results.push_back(simulate(s, c));
  write_run_folder(out, s, results);
  for (const RunResult& r : results) {
    double iae = 0;
    for (int i : r.dofs) iae += r.metrics.IAE[i];
    std::printf("%-10s sum IAE %.4f  (%.3f s)\n", r.controller.c_str(), iae, r.wall_time_s);
  }

  // It tunes like any other: 20 simulations on a 10 s horizon.
  Scenario quick = s;
  quick.simulation.horizon_s = 10;
  TuneOptions o;
  o.budget = 20;
  const TuneResult t = tune(quick, "mine", o);
  std::printf("tuned 'mine' on 10 s: ITAE %.4f -> %.4f\n%s", t.start_objective, t.best_objective,
              tuned_gains_yaml(t, s.dofs()).c_str());
  std::printf("-> %s\n", out.string().c_str());
  return 0;
}
