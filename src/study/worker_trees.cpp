#include "study/worker_trees.h"

#include <algorithm>
#include <cstddef>

namespace uuvtrack {

namespace {

/// yaml-cpp keeps every node a tree has ever held until the tree goes: after this many runs set
/// in one tree, the worker starts again from a fresh copy of its pristine tree (which bounds
/// the memory of setting values run after run; a copy costs about as much as a few runs' sets).
constexpr int kRunsPerTree = 256;

}  // namespace

WorkerTrees::WorkerTrees(const Study& study, int workers)
    : study_(study), trees_(static_cast<std::size_t>(std::max(workers, 1))) {
  const YAML::Node first = study_run_tree(study, study_run(study, 0));
  for (Tree& t : trees_) t.pristine = YAML::Clone(first);
}

YAML::Node& WorkerTrees::tree_of(int w, const StudyRun& run) {
  Tree& t = trees_.at(static_cast<std::size_t>(w));
  if (t.runs++ % kRunsPerTree == 0) t.current.reset(YAML::Clone(t.pristine));
  set_run_values(study_, run, t.current);
  return t.current;
}

}  // namespace uuvtrack
