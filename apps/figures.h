#pragma once
/// Drawing the figures and report.html of an output folder with the Python package
/// (python/uuvtrack, matplotlib), when Python and matplotlib are present.

#include <filesystem>

namespace uuvtrack::cli {

/// Runs `python3 -m uuvtrack.render DIR`. When Python or matplotlib is missing, says once how
/// to get the figures and returns false; the run itself still succeeds.
bool render_figures(const std::filesystem::path& dir);

}  // namespace uuvtrack::cli
