#pragma once
/// Turning run results into the output folder of docs/output-format.md.

#include <filesystem>
#include <string>
#include <vector>

#include "uuvtrack/scenario.h"
#include "uuvtrack/simulation.h"

namespace uuvtrack {

/// The CSV time series of one run: '# ' comment lines (provenance, units), a header, rows.
std::string log_csv(const Scenario& scenario, const RunResult& result);

/// metrics.json: the scenario as run and every metric of every controller.
std::string metrics_json(const Scenario& scenario, const std::vector<RunResult>& results);

/// metrics.md: the same as Markdown tables.
std::string metrics_markdown(const Scenario& scenario, const std::vector<RunResult>& results);

/// Makes `dir` ready to be an output folder before anything runs: creates it (and its parents)
/// when missing and checks it is writable. Otherwise an InputError "<label> DIR: exists and is
/// not a directory" (or "cannot create the directory: ...", "not writable (...)"); the CLI
/// passes the label "--out".
void prepare_output_dir(const std::filesystem::path& dir,
                        const std::string& label = "output folder");

/// Writes DIR/NAME.csv per result, metrics.json, metrics.md and scenario.yaml, each atomically
/// (metrics.json last). Creates DIR if needed.
void write_run_folder(const std::filesystem::path& dir, const Scenario& scenario,
                      const std::vector<RunResult>& results);

}  // namespace uuvtrack
