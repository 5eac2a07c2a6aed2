#pragma once
/// Drawing the figures and report.html of an output folder with the Python package
/// (python/uuvtrack, matplotlib), when Python and matplotlib are present.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace uuvtrack::cli {

/// How the figures are drawn: formats besides PNG and legend labels.
struct FigureOptions {
  std::string formats;              ///< e.g. "png,svg,pdf"; empty: the default (png,svg)
  std::vector<std::string> labels;  ///< NAME=LABEL, the legend label of a controller
  /// The arguments they give `python3 -m uuvtrack.render`.
  std::vector<std::string> render_arguments() const;
};

/// Adds --formats (png, svg, pdf, comma-separated) to a subcommand (study, merge: their figures
/// have no legend labels to change).
void add_formats_option(CLI::App& app, std::string& formats);

/// Adds --formats and --labels to a subcommand.
void add_figure_options(CLI::App& app, FigureOptions& options);

/// Runs `python3 -m uuvtrack.render DIR` (DIR: the staging folder being written), as a child
/// process the interrupt handling stops on SIGINT/SIGTERM. When Python or matplotlib is
/// missing, says once how to get the figures (naming `shown`, the output folder the user
/// asked for) and returns false; the run itself still succeeds.
bool render_figures(const std::filesystem::path& dir, const std::filesystem::path& shown,
                    const FigureOptions& options = {});

}  // namespace uuvtrack::cli
