// A study's run trees, one per worker (src/study/worker_trees.h): each holds exactly the run's
// tree (across the fresh copies a worker makes every 256 runs), workers' trees are apart, and
// several workers set values at once without touching the base tree.

#include "study/worker_trees.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "uuvtrack/core/parallel.h"

namespace uuvtrack {
namespace {

namespace fs = std::filesystem;

Study plant_study() {
  return load_study_text(
      "scenario: ../scenarios/paper/condition1.yaml\n"
      "runs: 600\n"
      "vary:\n"
      "  - {key: \"disturbance.delta[0].cos.phi\", uniform: [-3, 3]}\n"
      "  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}\n",
      "test.yaml", fs::path(UUVTRACK_SOURCE_DIR) / "studies");
}

std::string dump(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return out.c_str();
}

TEST(WorkerTrees, EachRunsTreeIsTheRunsTreeAcrossTheFreshCopies) {
  const Study s = plant_study();
  WorkerTrees trees(s, 1);
  for (long i = 0; i < 600; ++i) {  // past the fresh copies at runs 256 and 512
    const StudyRun run = study_run(s, i);
    ASSERT_EQ(dump(trees.tree_of(0, run)), dump(study_run_tree(s, run))) << "run " << i;
  }
}

TEST(WorkerTrees, OneWorkersValuesDoNotReachAnothersTreeNorTheBaseTree) {
  const Study s = plant_study();
  const std::string base = dump(s.base_tree);
  WorkerTrees trees(s, 2);
  const StudyRun a = study_run(s, 3), b = study_run(s, 4);
  const YAML::Node& tree_a = trees.tree_of(0, a);
  trees.tree_of(1, b);
  EXPECT_EQ(dump(tree_a), dump(study_run_tree(s, a)));
  EXPECT_NE(dump(tree_a), dump(study_run_tree(s, b)));
  EXPECT_EQ(dump(s.base_tree), base);
}

TEST(WorkerTrees, WorkersSetTheirRunsAtOnceEachGettingItsRunsTree) {
  const Study s = plant_study();
  const int jobs = 4;
  std::vector<std::string> expected(300), got(300);
  for (std::size_t i = 0; i < expected.size(); ++i)
    expected[i] = dump(study_run_tree(s, study_run(s, static_cast<long>(i))));
  WorkerTrees trees(s, jobs);
  parallel_for_by_worker(got.size(), jobs, [&](int w, std::size_t i) {
    got[i] = dump(trees.tree_of(w, study_run(s, static_cast<long>(i))));
  });
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "run " << i;
}

}  // namespace
}  // namespace uuvtrack
