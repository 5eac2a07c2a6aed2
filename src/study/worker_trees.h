#pragma once
/// The scenario trees a study's workers set their runs' values in: one tree per worker, made on
/// the calling thread before the workers start. A worker then reads and writes only its own tree,
/// never the study's base tree, so no lock guards the base tree and no run copies it. (yaml-cpp
/// does not promise that one tree may be read from several threads at once: a read copies the
/// tree's shared memory holder and may create a node for a missing key.)

#include <yaml-cpp/yaml.h>

#include <vector>

#include "uuvtrack/study/study_file.h"

namespace uuvtrack {

class WorkerTrees {
 public:
  /// One tree for each of `workers` workers (at least one), each equal to study_run_tree of the
  /// study's run 0. Call on one thread, before the workers start.
  WorkerTrees(const Study& study, int workers);

  /// Worker w's tree holding `run`'s values: equal to study_run_tree(study, run). Only worker w
  /// may call it with w, and the tree is valid until its next call with w. The caller may change
  /// the tree (study_run_scenario removes keys the loader does not take).
  YAML::Node& tree_of(int w, const StudyRun& run);

 private:
  struct Tree {
    YAML::Node pristine;  ///< the worker's own copy of the run tree, never changed
    YAML::Node current;   ///< the tree the worker's runs are set in
    int runs = 0;         ///< runs set in `current` since it was copied from `pristine`
  };
  const Study& study_;
  std::vector<Tree> trees_;
};

}  // namespace uuvtrack
