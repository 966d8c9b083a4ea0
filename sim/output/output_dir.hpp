// All-or-nothing output directories.
//
// A run writes several files (images, stats.json, ...). If it fails halfway,
// a half-written set of files next to an older complete set is worse than
// nothing: a reader cannot tell which files belong together. OutputDir makes
// the files of a run appear together or not at all.
#pragma once

#include <filesystem>
#include <string>

namespace rs {

// Collects a run's files in a private staging directory and publishes them
// into the final directory only when the run calls commit().
//
// The staging directory is a hidden, uniquely named sibling of the final
// directory (same parent), so it is on the same file system and commit() can
// move each file with rename(2), which replaces a same-named file atomically.
// Files already in the final directory that the run did not write are left
// alone. Without commit(), the destructor deletes the staging directory and
// everything in it, so a failed run leaves no output files behind.
//
// Errors throw std::runtime_error naming the path and the errno text.
class OutputDir {
 public:
  // Creates the staging directory (and the final directory's parent, which
  // must exist to hold it). The final directory itself is created only by
  // commit(), so a run that never commits does not create it.
  explicit OutputDir(const std::filesystem::path& final_dir);

  // Removes the staging directory if commit() was not called (or failed).
  // Never throws: it runs during stack unwinding after a failed run.
  ~OutputDir();

  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // The path to write `filename` to: a file in the staging directory.
  // `filename` must be a plain file name (no directory part, not "." or
  // ".."), because commit() publishes a flat set of files. Throws
  // std::invalid_argument otherwise, and std::logic_error after commit().
  std::string path(const std::string& filename) const;

  // Creates the final directory if needed, moves every staged file into it
  // (replacing same-named files), and removes the staging directory.
  // Each move is atomic, but the set is not: if a move fails partway (which
  // needs something like a same-named directory in the way), the files
  // already moved stay published and the rest are deleted with the staging
  // directory. Throws std::logic_error if called twice.
  void commit();

  const std::filesystem::path& final_dir() const { return final_dir_; }
  const std::filesystem::path& staging_dir() const { return staging_dir_; }
  bool committed() const { return committed_; }

 private:
  std::filesystem::path final_dir_;
  std::filesystem::path staging_dir_;
  bool committed_ = false;
};

}  // namespace rs
