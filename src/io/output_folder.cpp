#include "uuvtrack/io/output_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string_view>

#include "uuvtrack/io/atomic_file.h"
#include "uuvtrack/core/input_error.h"

namespace uuvtrack {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kStaging = ".uuvtrack-staging-";
constexpr std::string_view kOld = ".uuvtrack-old-";
constexpr const char* kMarkerText =
    "This folder was written by uuvtrack. The next uuvtrack run with this folder as its output "
    "replaces it as a whole.\n";

/// ".NAME.uuvtrack-staging-PID-N" beside `target` (N counts the folders of this process).
fs::path sibling(const fs::path& target, std::string_view kind) {
  static std::atomic<unsigned> counter{0};
  return target.parent_path() /
         fmt::format(".{}{}{}-{}", target.filename().string(), kind, ::getpid(), counter++);
}

/// Whether the process that made a staging folder named `.NAME<kind>PID-N` is gone.
bool left_by_a_dead_process(const std::string& name, std::string_view prefix) {
  if (!name.starts_with(prefix)) return false;
  const std::string rest = name.substr(prefix.size());
  const size_t dash = rest.find('-');
  if (dash == 0 || dash == std::string::npos) return false;
  long pid = 0;
  for (size_t i = 0; i < dash; ++i) {
    if (rest[i] < '0' || rest[i] > '9' || pid > 1'000'000'000) return false;
    pid = pid * 10 + (rest[i] - '0');
  }
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

bool is_marked(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::symlink_status(dir / kOutputMarker, ec));
}

/// Whether the folder's marker says it is a study's.
bool is_study_folder(const fs::path& dir) {
  if (!is_marked(dir)) return false;
  std::ifstream in(dir / kOutputMarker, std::ios::binary);
  std::string text(256, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  return text == kStudyMarkerText;
}

}  // namespace

fs::path check_output_folder(const fs::path& out, const std::string& label, OutputKind kind) {
  std::error_code ec;
  fs::path target = fs::weakly_canonical(fs::absolute(out, ec), ec);
  if (ec) target = fs::absolute(out).lexically_normal();
  if (target.has_filename() == false) target = target.parent_path();  // "dir/" is "dir"
  if (target == target.root_path() || target.filename().empty() || target.filename() == "." ||
      target.filename() == "..")
    throw InputError(fmt::format("{} {}: cannot be an output folder: expected a folder below /",
                                 label, out.string()));
  const fs::file_status st = fs::status(target, ec);
  if (!fs::exists(st)) {
    // The nearest existing ancestor must be a folder, or nothing can be made below it.
    for (fs::path up = target.parent_path(); !up.empty() && up != up.parent_path();
         up = up.parent_path()) {
      const fs::file_status a = fs::status(up, ec);
      if (!fs::exists(a)) continue;
      if (!fs::is_directory(a))
        throw InputError(fmt::format("{} {}: cannot create the directory: {} is not a directory",
                                     label, out.string(), up.string()));
      break;
    }
    return target;
  }
  if (!fs::is_directory(st))
    throw InputError(fmt::format("{} {}: exists and is not a directory", label, out.string()));
  if (fs::is_empty(target, ec)) return target;
  if (is_marked(target)) {
    const bool study = is_study_folder(target);
    if (kind == OutputKind::Study && !study)
      throw InputError(fmt::format(
          "{} {}: is the output folder of another uuvtrack command (a run's, the paper's, a "
          "tuning's), not a study's: a study writes into its folder in place and would mix "
          "its files with those; expected a new folder, an empty one or an earlier study's",
          label, out.string()));
    if (kind == OutputKind::Replaced && study)
      throw InputError(fmt::format(
          "{} {}: is a study's folder: this command would replace it as a whole and the "
          "study's results would be lost; expected a new folder, an empty one or an earlier "
          "output of this command",
          label, out.string()));
    return target;
  }
  throw InputError(fmt::format(
      "{} {}: exists, is not empty and is not a uuvtrack output folder (it has no {} file): "
      "refusing to replace it; expected a new folder, an empty one or an earlier output of "
      "uuvtrack",
      label, out.string(), kOutputMarker));
}

void remove_stale_staging(const fs::path& target) {
  std::string base = ".";  // appended: GCC 12 warns falsely (-Wrestrict) on "." + string
  base += target.filename().string();
  std::error_code ec;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    for (const std::string_view kind : {kStaging, kOld}) {
      std::string prefix = base;
      prefix += kind;
      std::error_code ignored;
      if (left_by_a_dead_process(name, prefix) && fs::is_directory(it->path(), ignored))
        fs::remove_all(it->path(), ignored);
    }
  }
}

StagedFolder::StagedFolder(const fs::path& out, const std::string& label, OutputKind kind)
    : target_(check_output_folder(out, label, kind)), label_(label), kind_(kind) {
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec)
    throw OutputError(fmt::format("{} {}: cannot create the folder {}: {}", label, out.string(),
                                  target_.parent_path().string(), ec.message()));
  remove_stale_staging(target_);
  staging_ = sibling(target_, kStaging);
  if (::mkdir(staging_.c_str(), 0755) != 0)
    throw OutputError(fmt::format("{} {}: cannot create the folder {}: {}", label, out.string(),
                                  staging_.string(), std::strerror(errno)));
  try {
    write_file_atomic(staging_ / kOutputMarker,
                      kind == OutputKind::Study ? kStudyMarkerText : kMarkerText);
  } catch (...) {
    discard();
    throw;
  }
}

StagedFolder::~StagedFolder() { discard(); }

void StagedFolder::discard() noexcept {
  if (done_) return;
  done_ = true;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedFolder::commit() {
  if (done_)
    throw OutputError(fmt::format("{}: already committed or discarded", staging_.string()));
  // The folder may have changed since the constructor's check: check again.
  check_output_folder(target_, label_, kind_);
  std::error_code ec;
  if (!fs::exists(target_, ec)) {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0)
      throw OutputError(fmt::format("cannot rename {} to {}: {}", staging_.string(),
                                    target_.string(), std::strerror(errno)));
    done_ = true;
    return;
  }
  // Atomic: at every instant the target path holds either the old folder or the new one.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    done_ = false;  // staging_ now holds the old folder: discard() removes it
    discard();
    return;
  }
  if (errno != EINVAL && errno != ENOSYS)
    throw OutputError(fmt::format("cannot replace {} by {}: {}", target_.string(),
                                  staging_.string(), std::strerror(errno)));
  // A file system without RENAME_EXCHANGE: move the old folder aside, then the new one in.
  const fs::path old = sibling(target_, kOld);
  if (std::rename(target_.c_str(), old.c_str()) != 0)
    throw OutputError(fmt::format("cannot rename {} to {}: {}", target_.string(), old.string(),
                                  std::strerror(errno)));
  if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    std::rename(old.c_str(), target_.c_str());  // put the old folder back
    throw OutputError(fmt::format("cannot rename {} to {}: {}", staging_.string(), target_.string(),
                                  std::strerror(error)));
  }
  done_ = true;
  fs::remove_all(old, ec);
}

}  // namespace uuvtrack
