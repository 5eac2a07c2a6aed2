#pragma once
// Reading an input file through a FileReader, or an InputError that says why not: the one
// place the scenario loader and the scenario tree read a file named in a scenario (the vehicle
// file) or given on the command line. Private to the library (not installed).

#include <filesystem>
#include <string>

#include "uuvtrack/io/scenario_loader.h"

namespace uuvtrack {

/// The text of `path` read with `reader`. Refuses a path that is not a regular file before
/// reading it (input_file.h), and throws InputError "<path>: cannot read the <what>: ..." when
/// the reader cannot read it (no such file, permissions).
std::string read_input_or_fail(const std::filesystem::path& path, const FileReader& reader,
                               const std::string& what);

}  // namespace uuvtrack
