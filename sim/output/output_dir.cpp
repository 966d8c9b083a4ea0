#include "output/output_dir.hpp"

#include <cerrno>
#include <cstdio>
#include <stdexcept>
#include <system_error>
#include <unistd.h>
#include <vector>

#include <stdlib.h>  // mkdtemp

namespace rs {

namespace fs = std::filesystem;

namespace {

// The message every failure carries: what was tried, on which path, and why.
// std::error_code's message is the errno text, and unlike strerror() it is
// safe to call from several threads.
[[noreturn]] void fail(const std::string& what, const fs::path& path, int err) {
  throw std::runtime_error(what + " " + path.string() + ": " +
                           std::error_code(err, std::generic_category()).message());
}

}  // namespace

OutputDir::OutputDir(const fs::path& final_dir) {
  // An absolute, normalised path makes "out", "out/" and "./out" the same
  // directory and gives "." a real name and parent to put the sibling in.
  fs::path p = fs::absolute(final_dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // a trailing slash leaves an empty name
  if (p.filename().empty() || p == p.root_path()) {
    throw std::invalid_argument("output directory has no name: " + final_dir.string());
  }
  final_dir_ = p;

  const fs::path parent = p.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) fail("cannot create directory", parent, ec.value());

  // The leading dot hides the staging directory from a casual `ls`; the
  // random suffix from mkdtemp keeps concurrent runs into the same final
  // directory from sharing (and deleting) each other's staging area.
  // (Built by appending: GCC 12 at -O2 gives a false -Wrestrict warning for
  // the equivalent "." + name + suffix.)
  std::string name = ".";
  name += p.filename().string();
  name += ".staging-XXXXXX";
  std::string templ = (parent / name).string();
  if (::mkdtemp(templ.data()) == nullptr) fail("cannot create staging directory", templ, errno);
  staging_dir_ = templ;
}

OutputDir::~OutputDir() {
  if (staging_dir_.empty()) return;
  // Best effort: a destructor must not throw, and a leftover hidden
  // directory is harmless compared with terminating the program.
  std::error_code ec;
  fs::remove_all(staging_dir_, ec);
}

std::string OutputDir::path(const std::string& filename) const {
  if (committed_) throw std::logic_error("OutputDir::path after commit: " + filename);
  // commit() moves only the staging directory's direct entries, so a name
  // with a directory part would either fail to open or escape the staging
  // directory and bypass the all-or-nothing rule.
  if (filename.empty() || filename == "." || filename == ".." ||
      filename.find('/') != std::string::npos) {
    throw std::invalid_argument("not a plain file name: '" + filename + "'");
  }
  return (staging_dir_ / filename).string();
}

void OutputDir::commit() {
  if (committed_) throw std::logic_error("OutputDir::commit called twice for " + final_dir_.string());

  std::error_code ec;
  fs::create_directories(final_dir_, ec);
  if (ec) fail("cannot create directory", final_dir_, ec.value());
  if (!fs::is_directory(final_dir_, ec)) fail("cannot use output directory", final_dir_, ENOTDIR);

  // List first, then move: renaming entries out of a directory while
  // iterating it is not guaranteed to visit every entry.
  std::vector<fs::path> staged;
  for (fs::directory_iterator it(staging_dir_, ec), end; !ec && it != end; it.increment(ec)) {
    staged.push_back(it->path());
  }
  if (ec) fail("cannot list staging directory", staging_dir_, ec.value());

  for (const fs::path& src : staged) {
    const fs::path dst = final_dir_ / src.filename();
    // Same file system (sibling directories), so rename(2) is atomic and
    // replaces an existing file: readers see the old file or the new one,
    // never a partial one.
    if (::rename(src.c_str(), dst.c_str()) != 0) {
      fail("cannot move " + src.string() + " to", dst, errno);
    }
  }
  committed_ = true;

  if (::rmdir(staging_dir_.c_str()) != 0) fail("cannot remove staging directory", staging_dir_, errno);
  staging_dir_.clear();
}

}  // namespace rs
