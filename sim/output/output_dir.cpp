#include "output/output_dir.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

#include <stdlib.h>  // mkdtemp, mkstemp

namespace rs {

namespace fs = std::filesystem;

namespace {

// The message every failure carries: what was tried, on which path, and why.
// std::error_code's message is the errno text, and unlike strerror() it is
// safe to call from several threads.
[[noreturn]] void fail(const std::string& what, const fs::path& path, int err) {
  throw OutputPathError(what + " " + path.string() + ": " + std::error_code(err, std::generic_category()).message());
}

// An absolute, normalised path without a trailing slash: "out", "out/" and
// "./out" are the same, and "." gets a real name and parent.
fs::path normalised(const fs::path& p, const char* what) {
  if (p.empty()) throw OutputPathError(std::string(what) + " is an empty path");
  fs::path a = fs::absolute(p).lexically_normal();
  if (a.filename().empty()) a = a.parent_path();
  if (a.filename().empty() || a == a.root_path()) throw OutputPathError(std::string(what) + " " + p.string() + " has no name");
  return a;
}

// The process's umask (read by setting it and setting it back), for the
// permissions mkdir(2) and creat(2) would give: mkdtemp and mkstemp give 0700
// and 0600, and the staged folder and files become the final ones.
mode_t current_umask() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return mask;
}

bool exists_no_follow(const fs::path& p) {
  struct stat st;
  return ::lstat(p.c_str(), &st) == 0;
}

}  // namespace

fs::path nearest_existing_dir(const fs::path& p) {
  fs::path d = p;
  while (true) {
    struct stat st;
    if (::stat(d.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) fail("cannot use", d, ENOTDIR);
      return d;
    }
    if (errno != ENOENT) fail("cannot use", d, errno);
    if (d == d.root_path() || !d.has_parent_path()) fail("cannot use", d, ENOENT);
    d = d.parent_path();
  }
}

// ---------------------------------------------------------------------------
// OutputDir

OutputDir::OutputDir(const fs::path& final_dir, std::function<bool(const std::string&)> ours, bool overwrite)
    : ours_(std::move(ours)), overwrite_(overwrite) {
  final_dir_ = normalised(final_dir, "output directory");

  // The folder the run is started in, or one holding it, would be deleted
  // with whatever it holds when the new folder takes its place.
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    const auto [a, b] = std::mismatch(final_dir_.begin(), final_dir_.end(), cwd.begin(), cwd.end());
    if (a == final_dir_.end())
      throw OutputPathError("output directory " + final_dir_.string() +
                            " holds the current directory; rastersim replaces its output folder as a whole");
  }

  const fs::path base = nearest_existing_dir(final_dir_.parent_path());
  if (exists_no_follow(final_dir_)) {
    // A link would be replaced by the new folder and its target left as it was.
    if (fs::is_symlink(final_dir_, ec))
      throw OutputPathError("output directory " + final_dir_.string() +
                            " is a symbolic link; name the folder it points to");
    if (!fs::is_directory(final_dir_, ec)) fail("cannot use output directory", final_dir_, ENOTDIR);
    check_final();
  }

  // The leading dot hides the staging folder from a casual `ls`; the random
  // suffix from mkdtemp keeps concurrent runs into the same final folder
  // from sharing (and deleting) each other's staging area. (Built by
  // appending: GCC 12 at -O2 gives a false -Wrestrict warning for
  // "." + name + suffix.)
  std::string name = ".";
  name += final_dir_.filename().string();
  name += ".staging-XXXXXX";
  std::string templ = (base / name).string();
  if (::mkdtemp(templ.data()) == nullptr) fail("cannot create a staging folder in", base, errno);
  staging_dir_ = templ;
  fs::permissions(staging_dir_, fs::perms(0777 & ~current_umask()), ec);
}

OutputDir::~OutputDir() {
  if (staging_dir_.empty()) return;
  // Best effort: a destructor must not throw, and a leftover hidden
  // folder is harmless compared with terminating the program.
  std::error_code ec;
  fs::remove_all(staging_dir_, ec);
}

void OutputDir::check_final() const {
  if (overwrite_) return;
  std::error_code ec;
  for (fs::directory_iterator it(final_dir_, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (!it->is_regular_file(ec) || !ours_ || !ours_(n)) {
      throw OutputPathError("output directory " + final_dir_.string() + " holds '" + n +
                            "', which is not a rastersim output; rastersim replaces the folder as a whole, so "
                            "choose another folder or pass --overwrite to replace it with all it holds");
    }
  }
  if (ec) fail("cannot list output directory", final_dir_, ec.value());
}

std::string OutputDir::path(const std::string& filename) const {
  if (committed_) throw std::logic_error("OutputDir::path after commit: " + filename);
  // The folder is flat: a name with a directory part would either fail to
  // open or escape the staging folder and bypass the all-or-nothing rule.
  if (filename.empty() || filename == "." || filename == ".." || filename.find('/') != std::string::npos) {
    throw std::invalid_argument("not a plain file name: '" + filename + "'");
  }
  return (staging_dir_ / filename).string();
}

std::vector<std::string> OutputDir::staged_names() const {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(staging_dir_, ec), end; !ec && it != end; it.increment(ec))
    names.push_back(it->path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void OutputDir::commit() {
  if (committed_) throw std::logic_error("OutputDir::commit called twice for " + final_dir_.string());

  std::error_code ec;
  fs::create_directories(final_dir_.parent_path(), ec);
  if (ec) fail("cannot create directory", final_dir_.parent_path(), ec.value());

  if (exists_no_follow(final_dir_)) {
    if (!fs::is_directory(final_dir_, ec) || fs::is_symlink(final_dir_, ec))
      fail("cannot use output directory", final_dir_, ENOTDIR);
    check_final();  // again: something may have been put there while the run went on
    // One atomic exchange: the staging path then names the old folder.
    if (::renameat2(AT_FDCWD, staging_dir_.c_str(), AT_FDCWD, final_dir_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(staging_dir_, ec);
      staging_dir_.clear();
      return;
    }
    if (errno != EINVAL && errno != ENOSYS) fail("cannot replace output directory", final_dir_, errno);
    // A file system without the exchange: move the old folder aside first.
    std::string old = (final_dir_.parent_path() / ("." + final_dir_.filename().string() + ".old-XXXXXX")).string();
    if (::mkdtemp(old.data()) == nullptr) fail("cannot create a folder beside", final_dir_, errno);
    if (::rename(final_dir_.c_str(), old.c_str()) != 0) {
      const int err = errno;
      ::rmdir(old.c_str());
      fail("cannot move aside output directory", final_dir_, err);
    }
    if (::rename(staging_dir_.c_str(), final_dir_.c_str()) != 0) {
      const int err = errno;
      ::rename(old.c_str(), final_dir_.c_str());  // put the old folder back
      fail("cannot replace output directory", final_dir_, err);
    }
    committed_ = true;
    staging_dir_.clear();
    fs::remove_all(old, ec);
    return;
  }
  if (::rename(staging_dir_.c_str(), final_dir_.c_str()) != 0) fail("cannot create output directory", final_dir_, errno);
  committed_ = true;
  staging_dir_.clear();
}

// ---------------------------------------------------------------------------
// OutputFile

OutputFile::OutputFile(const fs::path& final_path) {
  final_ = normalised(final_path, "output file");
  std::error_code ec;
  if (fs::is_directory(final_, ec)) fail("cannot write", final_, EISDIR);
  const fs::path base = nearest_existing_dir(final_.parent_path());
  std::string name = ".";
  name += final_.filename().string();
  name += ".staging-XXXXXX";
  std::string templ = (base / name).string();
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) fail("cannot create a staging file in", base, errno);
  ::close(fd);
  staging_ = templ;
}

OutputFile::~OutputFile() {
  if (!committed_ && !staging_.empty()) std::remove(staging_.c_str());
}

bool OutputFile::commit() {
  if (committed_) throw std::logic_error("OutputFile::commit called twice for " + final_.string());
  committed_ = true;
  std::error_code ec;
  if (!exists_no_follow(staging_)) {
    fs::remove(final_, ec);  // an older run's file: not this run's output
    return false;
  }
  fs::create_directories(final_.parent_path(), ec);
  if (ec) fail("cannot create directory", final_.parent_path(), ec.value());
  ::chmod(staging_.c_str(), 0666 & ~current_umask());  // a new file's permissions, not mkstemp's 0600
  if (::rename(staging_.c_str(), final_.c_str()) != 0) {
    const int err = errno;
    std::remove(staging_.c_str());
    fail("cannot write", final_, err);
  }
  return true;
}

}  // namespace rs
