#pragma once
#include <string_view>

namespace uuvtrack {
/// The library version, e.g. "0.3.0": the project() version of CMakeLists.txt.
std::string_view version();
/// The short git commit the build was configured from, or "" when unknown.
std::string_view git_commit();
}  // namespace uuvtrack
