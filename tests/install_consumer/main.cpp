// Runs the paper's condition 1 for the first controller it lists, with an installed uuvtrack,
// and prints that run's IAE (Eq. 38): one line per DOF, then the sum as "IAE <value>".
// Only the public API (builtin.h, simulation.h).
#include <uuvtrack/paper/builtin.h>
#include <uuvtrack/simulation/simulation.h>

#include <cstdio>

int main() {
  const uuvtrack::Scenario scenario = uuvtrack::builtin_paper_scenario(1);
  if (scenario.controllers.empty()) {
    std::fprintf(stderr, "condition 1 lists no controller\n");
    return 1;
  }
  const uuvtrack::RunResult run = uuvtrack::simulate(scenario, scenario.controllers.front());
  std::printf("controller %s\n", run.controller.c_str());
  for (Eigen::Index i = 0; i < run.metrics.IAE.size(); ++i) {
    std::printf("IAE[%d] %.17g\n", static_cast<int>(i), run.metrics.IAE[i]);
  }
  std::printf("IAE %.17g\n", run.metrics.IAE.sum());
  return run.status == uuvtrack::RunStatus::Ok ? 0 : 2;
}
