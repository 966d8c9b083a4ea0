// All-or-nothing outputs: a run's folder replaced as a whole, single files
// beside it, nothing left behind by a run that fails or is stopped, and
// nothing destroyed that is not the run's.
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
// * OutputFile, a file named by its own flag (--dump-triangles, --wave,
//   bench --json): staged beside its final path and renamed into place.
//
// A rename replaces whatever the final path names, so what a path may name
// is checked first (docs/cli.md, "Outputs"):
// * a file the run reads (InputFiles: compared by device and inode, so also
//   through another name, a hard link or a symbolic link) is refused, and a
//   folder holding one is never replaced, not even with --overwrite;
// * a symbolic link is followed: the file it points to is written (staged
//   beside it), the link stays as it is, as a shell's `>` does;
// * a character device (/dev/null, a terminal) is written into when the run
//   commits, never replaced; a block device, a FIFO, a socket or a folder is
//   refused.
//
// Paths are checked when these objects are made, before any simulation, and
// no directory is created until commit: a run that fails creates nothing.
// Every staging folder and file is listed in a registry that a second stop
// signal empties (remove_staging_now) before the program ends at once.
#pragma once

#include <signal.h>
#include <sys/types.h>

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

// The files a run reads (its --triangles or --scene file, the images and
// meshes they name), which no output may replace or delete. Each is known by
// its device and inode, taken when it is added: a path that names it in
// another way (a symbolic link, a hard link, "./x" for "x") is the same
// file.
class InputFiles {
 public:
  // Adds the file `path` names (links followed); `role` says what it is to
  // the run in messages ("the --triangles file this run reads"). A path
  // that names nothing (yet) is skipped: reading it fails later with its
  // own message.
  void add(const std::filesystem::path& path, const std::string& role);

  // The words naming the input that (dev, ino) is, or empty if it is none:
  // its role, after its path when that is not `seen_as` (the path the
  // caller found it under): "/abs/in.tri, the --triangles file this run
  // reads".
  std::string which(dev_t dev, ino_t ino, const std::filesystem::path& seen_as = {}) const;
  bool empty() const { return files_.empty(); }
  void add_all(const InputFiles& other) { files_.insert(files_.end(), other.files_.begin(), other.files_.end()); }

 private:
  struct File {
    dev_t dev;
    ino_t ino;
    std::string path, role;
  };
  std::vector<File> files_;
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
  // A final directory holding one of `inputs` anywhere below it is refused
  // even with `overwrite`: replacing the folder would delete it.
  explicit OutputDir(const std::filesystem::path& final_dir,
                     std::function<bool(const std::string&)> ours = {}, bool overwrite = false,
                     InputFiles inputs = {});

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

  // More files the run reads, known only once its input is read (the
  // images a triangle file names): refused as the constructor's `inputs`
  // are (OutputPathError).
  void add_inputs(const InputFiles& more);

  const std::filesystem::path& final_dir() const { return final_dir_; }
  const std::filesystem::path& staging_dir() const { return staging_dir_; }
  bool committed() const { return committed_; }

 private:
  // Throws unless every entry of the existing final directory is ours, and
  // none below it is an input.
  void check_final() const;

  std::filesystem::path final_dir_;
  std::filesystem::path staging_dir_;
  std::function<bool(const std::string&)> ours_;
  bool overwrite_ = false;
  InputFiles inputs_;
  bool committed_ = false;
  int slot_ = -1;  // in the staging registry
};

class OutputFile {
 public:
  // Refuses (OutputPathError) a path that is an existing directory, lies
  // below a file, is one of `inputs`, or names a block device, a FIFO or a
  // socket; follows a symbolic link to the file it names; and reserves a
  // hidden, uniquely named staging file in the deepest existing directory on
  // the way to the file (beside a character device: in the run's temporary
  // directory).
  explicit OutputFile(const std::filesystem::path& final_path, InputFiles inputs = {});
  ~OutputFile();  // removes the staging file if not committed; never throws

  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Where to write the file.
  const std::string& path() const { return staging_; }

  // Publishes the file: creates the final path's parents and renames the
  // staging file into place (checking the path again first), or for a
  // character device copies it in. If the run removed the staging file (it
  // had nothing to write), an older regular file at the final path is
  // removed too, since it is not this run's: returns false then.
  bool commit();

  // More files the run reads, refused as the constructor's `inputs` are.
  void add_inputs(const InputFiles& more);

  // The path as given (absolute), and the file written: the same unless the
  // path is a symbolic link.
  const std::filesystem::path& final_path() const { return final_; }
  const std::filesystem::path& target() const { return target_; }
  bool is_device() const { return device_; }

 private:
  std::filesystem::path final_, target_;
  std::string staging_;
  InputFiles inputs_;
  bool device_ = false;
  bool committed_ = false;
  int slot_ = -1;  // in the staging registry
};

// Removes every staging folder and file that is not committed yet, with
// async-signal-safe calls only: for the stop handler's second signal, just
// before _exit (sim/interrupt.hpp). Safe at any moment, since publishing and
// cleaning up hold the stop signals off.
void remove_staging_now() noexcept;

// Holds SIGINT, SIGTERM and SIGHUP off this thread while it lives (they are
// delivered when it ends), so that a signal cannot come between two steps
// that must happen together.
class StopSignalsHeld {
 public:
  StopSignalsHeld();
  ~StopSignalsHeld();
  StopSignalsHeld(const StopSignalsHeld&) = delete;
  StopSignalsHeld& operator=(const StopSignalsHeld&) = delete;

 private:
  sigset_t old_;
};

}  // namespace rs
