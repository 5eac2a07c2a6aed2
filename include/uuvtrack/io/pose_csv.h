#pragma once
/// Timed poses from a CSV file, e.g. a planner's output: a header naming the columns, `t` and
/// any of the pose names x y z phi theta psi in any order (a missing pose column is 0), then
/// one row per time. Times (s) strictly increasing, every value a finite number, at least two
/// rows. Blank lines and lines starting with '#' are skipped; fields may be padded with
/// spaces; CRLF line ends are accepted. Every problem is an InputError naming the file, the
/// line and the column, e.g.
///   "path.csv:7: column 3 'y': value '1.2.3': expected a finite number".

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/core/types.h"

namespace uuvtrack {

/// The largest pose CSV read, bytes (16 MiB: about 200 000 rows of seven numbers).
inline constexpr std::size_t kMaxPoseCsvBytes = 16u << 20;

struct PoseTable {
  std::vector<double> times;  ///< s
  std::vector<Vec6> poses;    ///< m, rad: [x, y, z, phi, theta, psi]
};

/// Parses CSV text; `origin` names it in messages.
PoseTable parse_pose_csv(const std::string& text, const std::string& origin);

/// Reads `path` with `reader` (refusing files over kMaxPoseCsvBytes) and parses it.
PoseTable read_pose_csv(const std::filesystem::path& path,
                        const FileReader& reader = read_text_file);

}  // namespace uuvtrack
