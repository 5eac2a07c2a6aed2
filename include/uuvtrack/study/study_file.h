#pragma once
/// A study file: a scenario, what varies in it, how many runs, the seed (format in
/// docs/studies.md):
///
///     scenario: ../scenarios/paper/condition1.yaml   # relative to the study file
///     controllers: [fdo-ntsmc, ntsmc]                # optional subset, default all
///     runs: 100                                      # draws per grid point
///     seed: 1
///     vary:
///       - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}
///       - {key: "disturbance.delta[0].cos.phi", uniform: [-pi, pi]}
///       - {key: controllers.fdo-ntsmc.fdo.L, values: [10, 20, 30]}
///
/// Each `vary:` entry has a `key` (a path of key_path.h), exactly one of `values: [...]`,
/// `linspace: [a, b, n]` (grid axes) or `uniform: [a, b]`, `normal: [mean, sigma]`,
/// `truncated_normal: [mean, sigma, lo, hi]`, `log_uniform: [a, b]` (distributions), and
/// optionally `relative: true` (the value is the base value times the number).
///
/// Runs. Grid axes multiply: the grid points are their cartesian product, the last grid axis
/// of the `vary:` list varying fastest (like nested loops in list order). Distributions are
/// drawn `runs` times per grid point. Run index i (0-based) is grid point i / runs, draw
/// i % runs; the drawn values of run i come from random_stream(seed, i, RandomStream::StudyDraw),
/// one or more numbers per distribution in the order of the `vary:` list, so they depend only
/// on (study, seed, i). Uniform: std::uniform_real_distribution; normal:
/// std::normal_distribution; truncated normal: normal draws until one falls in [lo, hi];
/// log-uniform: exp of a uniform draw in [ln a, ln b].
///
/// Plant-only variation: when a `vehicle.*` key varies, every selected controller without a
/// `model:` of its own gets `model: {vehicle: <the base scenario's vehicle>}` in each run's
/// tree, so the controllers keep the nominal model while the plant changes (declared model
/// mismatch).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "uuvtrack/simulation/scenario.h"
#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {

/// Whether the scenario loader accepts a controller's own model (`controllers.<name>.model`).
/// Until it does, run_scenario() removes the `model:` keys that plant-only variation adds, and
/// the controllers then see the varied plant (no mismatch). The 6-DOF core flips this.
inline constexpr bool kLoaderAcceptsControllerModel = true;

/// The most rows a study may have (runs x controllers), checked at load before anything is
/// made: merge and the summary read runs.csv whole, about kStudyBytesPerRow of memory a row
/// (measured: `merge` of 6000 rows of the paper's 5 DOFs peaks at 101 MB, of 300 rows at 12 MB).
inline constexpr double kMaxStudyRows = 1e6;
inline constexpr double kStudyBytesPerRow = 16e3;

struct Variation {
  enum class Kind { Values, Linspace, Uniform, Normal, TruncatedNormal, LogUniform };
  std::string key;  ///< a key path of the scenario
  Kind kind = Kind::Values;
  std::vector<double> values;      ///< the grid values (Values, Linspace)
  std::vector<double> parameters;  ///< the distribution's numbers, as written
  bool relative = false;           ///< value = base x number
  double base = 0;                 ///< the base scenario's value at key (for relative variation)
  int line = 0;                    ///< where it is written in the study file (1-based)

  bool is_grid() const { return kind == Kind::Values || kind == Kind::Linspace; }
};

/// A validated study.
struct Study {
  std::string file;                     ///< the study file ("<string>" for text)
  std::string source_text;              ///< its text
  std::filesystem::path scenario_file;  ///< the scenario it names, resolved
  YAML::Node base_tree;  ///< the scenario, self-contained, with the study's --set applied
  DofSet dofs = DofSet::paper();  ///< the scenario vehicle's DOF set (the metrics' columns)
  /// The base scenario's load warnings (Scenario::warnings), shown once for the study; a
  /// run's own (its vary: moving m away from W) are not repeated per run (docs/studies.md).
  std::vector<std::string> warnings;
  std::vector<std::string> controllers;  ///< the controllers to run, in order
  long runs = 1;                         ///< draws per grid point
  std::uint64_t seed = 1;
  std::vector<Variation> vary;
  std::vector<std::string> assignments;  ///< --set KEY=VALUE applied to the base scenario

  /// Grid points: the product of the grid axes' lengths (1 without grid axes).
  long grid_points() const;
  /// All runs: grid_points() x runs.
  long run_count() const;
  /// Whether a `vehicle.*` key varies (plant-only variation).
  bool varies_plant() const;
};

/// Command-line overrides of a study file.
struct StudyOverrides {
  long runs = 0;          ///< > 0: replaces `runs:`
  bool has_seed = false;  ///< replaces `seed:`
  std::uint64_t seed = 0;
  std::vector<std::string> controllers;  ///< non-empty: replaces `controllers:`
  std::vector<std::string> assignments;  ///< --set KEY=VALUE on the base scenario
};

Study load_study_file(const std::filesystem::path& path, const StudyOverrides& overrides = {});
/// A study from text; the scenario path is relative to `base_dir`, read with `reader`.
Study load_study_text(const std::string& text, const std::string& origin,
                      const std::filesystem::path& base_dir, const StudyOverrides& overrides = {},
                      const FileReader& reader = read_text_file);

/// One run of a study: where it sits and the value each `vary:` entry takes.
struct StudyRun {
  long index = 0;
  long grid_point = 0;
  long draw = 0;
  std::vector<double> values;  ///< per `vary:` entry, the value set (after `relative`)
};

/// Run `index` (0 <= index < run_count()).
StudyRun study_run(const Study& study, long index);

/// The scenario tree of a run: the base tree with the run's values set and, for plant-only
/// variation, the controllers' nominal `model:` added.
YAML::Node study_run_tree(const Study& study, const StudyRun& run);

/// Sets the run's values in a tree made by study_run_tree for another run of the same study,
/// which then equals study_run_tree(study, run): every run sets the same keys, so a worker
/// can keep one tree instead of copying the base tree per run.
void set_run_values(const Study& study, const StudyRun& run, YAML::Node tree);

/// The run's scenario, loaded from its tree (see kLoaderAcceptsControllerModel); only the
/// study's controllers are kept, in the study's order.
Scenario study_run_scenario(const Study& study, const StudyRun& run);
/// The same from the run's tree made by study_run_tree or set_run_values (a study's worker
/// sets values in a tree of its own, src/study/worker_trees.h). The tree may be changed (the
/// `model:` keys removed, see above).
Scenario study_run_scenario(const Study& study, const StudyRun& run, YAML::Node tree);

}  // namespace uuvtrack
