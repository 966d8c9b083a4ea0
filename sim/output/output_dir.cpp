#include "output/output_dir.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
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

// ---- The staging registry
//
// A second stop signal ends the program at once (sim/interrupt.hpp), from
// inside the signal handler, where neither the heap nor std::filesystem may
// be used. So every staging folder and file is entered here, in fixed slots
// of plain characters, and remove_staging_now() removes what the slots name
// with system calls alone (open, getdents64, unlinkat, rmdir, unlink, all
// plain system calls that take no lock). A slot is filled before its state
// says so (release), and emptied only after what it names is gone or
// published; the steps in between run with the stop signals held, so the
// handler never sees a folder half made or half published.

enum SlotState : int { kFree = 0, kFilling = 1, kFolder = 2, kFile = 3 };
struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
static_assert(std::atomic<int>::is_always_lock_free, "the handler reads the slots' states");
// More than any command stages at once (render: a folder and three files).
constexpr int kSlots = 64;
Slot g_slots[kSlots];

int register_staging(const std::string& path, bool folder) {
  if (path.size() >= PATH_MAX) throw OutputPathError("staging path too long: " + path);
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(folder ? kFolder : kFile, std::memory_order_release);
    return i;
  }
  throw std::logic_error("more than " + std::to_string(kSlots) + " outputs staged at once");
}

void unregister_staging(int& slot) {
  if (slot >= 0) g_slots[slot].state.store(kFree, std::memory_order_release);
  slot = -1;
}

// A staging folder's files, then the folder (it is flat). Entries are
// unlinked while the folder is listed, which may make the listing skip
// some, so it is listed again until a pass finds nothing to remove; and
// again if another thread made a file meanwhile (rmdir: ENOTEMPTY).
void remove_folder_now(const char* path) noexcept {
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    alignas(struct dirent64) char buf[4096];
    for (int pass = 0; pass < 64; ++pass) {
      bool removed = false;
      if (::lseek(fd, 0, SEEK_SET) != 0) break;
      for (ssize_t n; (n = ::getdents64(fd, buf, sizeof buf)) > 0;) {
        for (ssize_t off = 0; off < n;) {
          const auto* d = reinterpret_cast<const struct dirent64*>(buf + off);
          off += d->d_reclen;
          const char* name = d->d_name;
          if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))) continue;
          if (::unlinkat(fd, name, 0) == 0) removed = true;
        }
      }
      if (!removed) break;
    }
    ::close(fd);
    if (::rmdir(path) == 0 || errno != ENOTEMPTY) return;
  }
}

// What a path that exists names, for messages: "a FIFO".
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

// The file a symbolic link at `p` leads to, through a chain of links (as
// open(2) would follow them); `p` itself if it is no link, or names nothing.
// A relative link is taken from its link's real folder (so "../x" means
// what it means to the kernel, also below a linked folder).
fs::path follow_links(const fs::path& p) {
  fs::path at = p;
  for (int hops = 0;; ++hops) {
    struct stat st;
    if (::lstat(at.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) break;
    if (hops == 40) fail("cannot follow the links of", p, ELOOP);
    std::error_code ec;
    const fs::path to = fs::read_symlink(at, ec);
    if (ec) fail("cannot read the link", at, ec.value());
    if (to.is_absolute()) {
      at = to;
    } else {
      const fs::path dir = fs::weakly_canonical(at.parent_path(), ec);
      if (ec) fail("cannot follow the link", at, ec.value());
      at = dir / to;
    }
  }
  return at.lexically_normal();
}

}  // namespace

StopSignalsHeld::StopSignalsHeld() {
  sigset_t block;
  sigemptyset(&block);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, s);
  pthread_sigmask(SIG_BLOCK, &block, &old_);
}

StopSignalsHeld::~StopSignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

void remove_staging_now() noexcept {
  for (Slot& s : g_slots) {
    const int state = s.state.load(std::memory_order_acquire);
    if (state == kFolder) remove_folder_now(s.path);
    if (state == kFile) ::unlink(s.path);
  }
}

// ---------------------------------------------------------------------------
// InputFiles

void InputFiles::add(const fs::path& path, const std::string& role) {
  struct stat st;
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return;
  files_.push_back({st.st_dev, st.st_ino, fs::absolute(path).lexically_normal().string(), role});
}

std::string InputFiles::which(dev_t dev, ino_t ino, const fs::path& seen_as) const {
  for (const File& f : files_)
    if (f.dev == dev && f.ino == ino) return f.path == seen_as.string() ? f.role : f.path + ", " + f.role;
  return {};
}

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

OutputDir::OutputDir(const fs::path& final_dir, std::function<bool(const std::string&)> ours, bool overwrite,
                     InputFiles inputs)
    : ours_(std::move(ours)), overwrite_(overwrite), inputs_(std::move(inputs)) {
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
  {
    const StopSignalsHeld held;  // made and entered in the registry together
    if (::mkdtemp(templ.data()) == nullptr) fail("cannot create a staging folder in", base, errno);
    staging_dir_ = templ;
    try {
      slot_ = register_staging(templ, true);
    } catch (...) {
      ::rmdir(templ.c_str());
      throw;
    }
  }
  fs::permissions(staging_dir_, fs::perms(0777 & ~current_umask()), ec);
}

OutputDir::~OutputDir() {
  if (staging_dir_.empty()) return;
  // Best effort: a destructor must not throw, and a leftover hidden
  // folder is harmless compared with terminating the program.
  const StopSignalsHeld held;
  std::error_code ec;
  fs::remove_all(staging_dir_, ec);
  unregister_staging(slot_);
}

void OutputDir::check_final() const {
  std::error_code ec;
  if (!inputs_.empty()) {
    // Below the folder at any depth, since --overwrite deletes it all; links
    // are not followed (deleting a link leaves what it points to).
    for (fs::recursive_directory_iterator it(final_dir_, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
      struct stat st;
      if (::lstat(it->path().c_str(), &st) != 0) continue;
      const std::string input = inputs_.which(st.st_dev, st.st_ino, it->path());
      if (!input.empty())
        throw OutputPathError("output directory " + final_dir_.string() + " holds " + it->path().string() + " (" +
                              input + "); rastersim replaces the folder as a whole, so choose another folder "
                              "(--overwrite does not change this)");
    }
    ec.clear();
  }
  if (overwrite_) return;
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

void OutputDir::add_inputs(const InputFiles& more) {
  inputs_.add_all(more);
  if (exists_no_follow(final_dir_)) check_final();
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

  // Held to the end, so that a stop signal finds the staging folder either
  // still staged (and removes it) or published.
  const StopSignalsHeld held;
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
      unregister_staging(slot_);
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
    unregister_staging(slot_);
    fs::remove_all(old, ec);
    return;
  }
  if (::rename(staging_dir_.c_str(), final_dir_.c_str()) != 0) fail("cannot create output directory", final_dir_, errno);
  committed_ = true;
  staging_dir_.clear();
  unregister_staging(slot_);
}

// ---------------------------------------------------------------------------
// OutputFile

namespace {

// Throws unless what exists at `path` (`st`, links followed) may be an
// output: a regular file that is not an input, or a character device
// (returns true then: written into, never replaced).
bool check_existing_output(const fs::path& path, const struct stat& st, const InputFiles& inputs) {
  if (S_ISREG(st.st_mode)) {
    const std::string input = inputs.which(st.st_dev, st.st_ino, path);
    if (!input.empty())
      throw OutputPathError("cannot write " + path.string() + ": it is " + input + "; an output never replaces "
                            "an input, so name another file");
    return false;
  }
  if (S_ISDIR(st.st_mode)) fail("cannot write", path, EISDIR);
  if (S_ISCHR(st.st_mode)) {
    if (::access(path.c_str(), W_OK) != 0) fail("cannot write", path, errno);
    return true;
  }
  // A rename would replace the node with a plain file, and writing into it
  // is no better: a FIFO blocks until someone reads it, a disk is not a file.
  throw OutputPathError("cannot write " + path.string() + ": it is " + kind_of(st.st_mode) +
                        "; rastersim writes outputs to regular files (or into a character device such as "
                        "/dev/null), so name a file");
}

}  // namespace

OutputFile::OutputFile(const fs::path& final_path, InputFiles inputs) : inputs_(std::move(inputs)) {
  final_ = normalised(final_path, "output file");
  // What the path names, through its links; an existing path below a
  // file is ENOTDIR here.
  struct stat st;
  if (::stat(final_.c_str(), &st) == 0) {
    device_ = check_existing_output(final_, st, inputs_);
  } else if (errno != ENOENT) {
    fail("cannot use", final_, errno);
  }
  // A device is written into where it is; a file (or a link's file) is
  // staged beside the file, for the rename.
  target_ = device_ ? final_ : follow_links(final_);
  const fs::path base = device_ ? fs::temp_directory_path() : nearest_existing_dir(target_.parent_path());
  std::string name = ".";
  name += target_.filename().string();
  name += ".staging-XXXXXX";
  std::string templ = (base / name).string();
  const StopSignalsHeld held;  // made and entered in the registry together
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) fail("cannot create a staging file in", base, errno);
  ::close(fd);
  try {
    slot_ = register_staging(templ, false);
  } catch (...) {
    ::unlink(templ.c_str());
    throw;
  }
  staging_ = templ;
}

void OutputFile::add_inputs(const InputFiles& more) {
  inputs_.add_all(more);
  struct stat st;
  if (!device_ && ::stat(target_.c_str(), &st) == 0) check_existing_output(target_, st, inputs_);
}

OutputFile::~OutputFile() {
  if (staging_.empty()) return;
  const StopSignalsHeld held;
  std::remove(staging_.c_str());
  unregister_staging(slot_);
}

namespace {

// Copies the file at `from` into the device `to` (opened for writing, not
// created, not truncated).
void copy_into_device(const std::string& from, const fs::path& to) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) fail("cannot read", from, errno);
  const int out = ::open(to.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (out < 0) {
    const int err = errno;
    ::close(in);
    fail("cannot write", to, err);
  }
  char buf[1 << 16];
  int err = 0;
  for (ssize_t n; err == 0 && (n = ::read(in, buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno != EINTR) err = errno;
      continue;
    }
    for (ssize_t done = 0; done < n;) {
      const ssize_t w = ::write(out, buf + done, size_t(n - done));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        err = w < 0 ? errno : EIO;
        break;
      }
      done += w;
    }
  }
  if (::close(out) != 0 && err == 0) err = errno;
  ::close(in);
  if (err != 0) fail("cannot write", to, err);
}

}  // namespace

bool OutputFile::commit() {
  if (committed_) throw std::logic_error("OutputFile::commit called twice for " + final_.string());
  committed_ = true;
  // Held to the end, so that a stop signal finds the staging file either
  // still staged (and removes it) or published.
  const StopSignalsHeld held;
  // The staging file goes whatever happens below (published, copied or refused).
  struct Cleanup {
    OutputFile& f;
    ~Cleanup() {
      if (!f.staging_.empty()) std::remove(f.staging_.c_str());
      f.staging_.clear();
      unregister_staging(f.slot_);
    }
  } cleanup{*this};

  const bool staged = exists_no_follow(staging_);
  if (device_) {
    if (staged) copy_into_device(staging_, target_);
    return staged;  // a device's content is never removed
  }
  // Again: something may have been put at the path while the run went on.
  struct stat st;
  bool exists = false;
  if (::stat(target_.c_str(), &st) == 0) {
    exists = true;
    if (check_existing_output(target_, st, inputs_))
      throw OutputPathError("cannot write " + target_.string() + ": it became a device while the run went on");
  } else if (errno != ENOENT) {
    fail("cannot use", target_, errno);
  }
  std::error_code ec;
  if (!staged) {
    if (exists) fs::remove(target_, ec);  // an older run's file: not this run's output
    return false;
  }
  fs::create_directories(target_.parent_path(), ec);
  if (ec) fail("cannot create directory", target_.parent_path(), ec.value());
  ::chmod(staging_.c_str(), 0666 & ~current_umask());  // a new file's permissions, not mkstemp's 0600
  if (::rename(staging_.c_str(), target_.c_str()) != 0) fail("cannot write", target_, errno);
  staging_.clear();
  return true;
}

}  // namespace rs
