#pragma once
/// Output folders replaced as a whole. Everything is written into a staging folder beside the
/// output folder, which is then swapped in, so that the folder holds the old run or the new
/// one, never a mix (a new CSV beside an old metrics.json, an old figure beside new metrics).
/// A marker file tells uuvtrack's own folders from others: a folder that is neither empty nor
/// marked is never replaced (`--out ~` must not wipe a home directory).

#include <filesystem>
#include <string>

namespace uuvtrack {

/// The file that marks a folder as uuvtrack's output (in every run folder and paper folder).
inline constexpr const char* kOutputMarker = ".uuvtrack-output";

/// The marker's text in a study's folder, which is written in place (not replaced as a whole):
/// the one kind of uuvtrack folder a study or a merge may write into, and the one kind a
/// command that replaces its folder (run, paper) refuses, as it would lose the study.
inline constexpr const char* kStudyMarkerText = "A uuvtrack study folder (docs/studies.md).\n";

/// What will become of an output folder: replaced as a whole (run, paper), or a study's
/// folder written in place (study, merge).
enum class OutputKind { Replaced, Study };

/// Checks that `out` may become an output folder: it does not exist, or is an empty folder,
/// or is a folder holding kOutputMarker of the right kind (for OutputKind::Study, a study's
/// marker; otherwise any marker but a study's). Returns it absolute, with symlinks resolved.
/// Otherwise an InputError "<label> OUT: ..." ("exists and is not a directory", "is not
/// empty and is not a uuvtrack output folder ...", "is the folder of a study ...").
std::filesystem::path check_output_folder(const std::filesystem::path& out,
                                          const std::string& label = "output folder",
                                          OutputKind kind = OutputKind::Replaced);

/// Removes what interrupted runs left beside `target` (staging and old folders of processes
/// that no longer exist, e.g. after SIGKILL). Failures are ignored.
void remove_stale_staging(const std::filesystem::path& target);

/// A staging folder for the output folder `out`: created (with its marker) beside it by the
/// constructor, which first checks `out` (check_output_folder), creates its parent folders and
/// removes stale staging folders; swapped in by commit(); removed, if not committed, by the
/// destructor. Throws InputError for an `out` that may not be replaced, OutputError when the
/// staging folder cannot be created.
class StagedFolder {
 public:
  /// With OutputKind::Study, `out` must be a study's folder (or new, or empty) and the staging
  /// folder is marked as a study's (a study re-run into its earlier folder, run_study).
  explicit StagedFolder(const std::filesystem::path& out,
                        const std::string& label = "output folder",
                        OutputKind kind = OutputKind::Replaced);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where to write: the staging folder.
  const std::filesystem::path& path() const { return staging_; }
  /// The output folder, absolute.
  const std::filesystem::path& target() const { return target_; }

  /// Puts the staging folder in place of the output folder: a rename when there was none, else
  /// an atomic exchange (renameat2 RENAME_EXCHANGE; two renames where that is unsupported),
  /// then removes the old folder. Throws OutputError (the output folder then is as it was).
  void commit();
  /// Removes the staging folder (also done by the destructor when not committed).
  void discard() noexcept;

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::string label_;
  OutputKind kind_ = OutputKind::Replaced;
  bool done_ = false;
};

}  // namespace uuvtrack
