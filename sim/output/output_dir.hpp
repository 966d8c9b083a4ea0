// All-or-nothing outputs: a run's folder replaced as a whole, single files
// beside it, nothing left behind by a run that fails or is stopped.
//
// A run writes several files (images, stats.json, waveforms, a triangle
// dump). A half-written set of files, or an older run's files next to a new
// run's stats.json, is worse than nothing: a reader cannot tell which files
// belong together. So every output is written under a hidden staging name
// and published only when the run commits:
//
// * OutputDir, the --out folder: staged as a whole folder and swapped in for
//   the old one in one rename, so the finished folder holds exactly the files
//   of the run that made it. A folder that holds anything rastersim did not
//   write is refused before the run starts (unless told to overwrite it).
// * OutputFile, a file named by its own flag (--dump-triangles, --wave):
//   staged beside its final path and renamed into place.
//
// Paths are checked when these objects are made, before any simulation, and
// no directory is created until commit: a run that fails creates nothing.
#pragma once

#include <filesystem>
#include <functional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs {

// An output path that cannot be used; what() names the path and the reason.
struct OutputPathError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The deepest directory that exists on the way to `p` (p itself if it is
// one). Throws OutputPathError if a component on the way is not a directory.
std::filesystem::path nearest_existing_dir(const std::filesystem::path& p);

class OutputDir {
 public:
  // `ours(name)` tells whether a regular file of that name, found in an
  // existing final directory, is one that rastersim writes. Unless
  // `overwrite`, a final directory holding anything else is refused
  // (OutputPathError naming it), here and again at commit. The staging
  // folder is made in the deepest existing directory on the way to the final
  // one (so on the same file system, and without creating any directory).
  explicit OutputDir(const std::filesystem::path& final_dir,
                     std::function<bool(const std::string&)> ours = {}, bool overwrite = false);

  // Removes the staging folder if commit() was not called (or failed).
  // Never throws: it runs during stack unwinding after a failed run.
  ~OutputDir();

  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // The path to write `filename` to: a file in the staging folder.
  // `filename` must be a plain file name (no directory part, not "." or
  // ".."): the folder is flat. Throws std::invalid_argument otherwise, and
  // std::logic_error after commit().
  std::string path(const std::string& filename) const;

  // The names of the files staged so far, sorted.
  std::vector<std::string> staged_names() const;

  // Creates the final directory's parents, then puts the staged folder in
  // place of the final one: with one atomic exchange of the two where the
  // file system allows it (else two renames), after which the old folder is
  // deleted. Readers see the old folder or the new one, never a mixture.
  // Throws std::logic_error if called twice.
  void commit();

  const std::filesystem::path& final_dir() const { return final_dir_; }
  const std::filesystem::path& staging_dir() const { return staging_dir_; }
  bool committed() const { return committed_; }

 private:
  // Throws unless every entry of the existing final directory is ours.
  void check_final() const;

  std::filesystem::path final_dir_;
  std::filesystem::path staging_dir_;
  std::function<bool(const std::string&)> ours_;
  bool overwrite_ = false;
  bool committed_ = false;
};

class OutputFile {
 public:
  // Refuses (OutputPathError) a path that is an existing directory or lies
  // below a file, and reserves a hidden, uniquely named staging file in the
  // deepest existing directory on the way to it.
  explicit OutputFile(const std::filesystem::path& final_path);
  ~OutputFile();  // removes the staging file if not committed; never throws

  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Where to write the file.
  const std::string& path() const { return staging_; }

  // Publishes the file: creates the final path's parents and renames the
  // staging file into place. If the run removed the staging file (it had
  // nothing to write), an older file at the final path is removed too, since
  // it is not this run's: returns false then.
  bool commit();

  const std::filesystem::path& final_path() const { return final_; }

 private:
  std::filesystem::path final_;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace rs
