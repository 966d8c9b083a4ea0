// Opening the files a run reads (input_file.hpp).
#include "host/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rs {
namespace {

// What a file that is not a regular one is, for the message.
const char* file_type_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "something else";
}

std::string size_words(uint64_t bytes) {
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// The checks on a file's status, shared by stat() before the open and
// fstat() after it.
void check_status(const std::string& path, const struct stat& st, const InputLimits& limits) {
  if (!S_ISREG(st.st_mode))
    throw InputFileError(path + ": is " + file_type_name(st.st_mode) + ", not a regular file");
  if (uint64_t(st.st_size) > limits.max_bytes)
    throw InputFileError(path + ": " + std::to_string(st.st_size) + " bytes; a " + limits.kind + " is read up to " +
                         size_words(limits.max_bytes));
}

// Opens `path` for reading after the checks, without blocking on anything
// that slipped past them; the descriptor, its status checked again.
int open_checked(const std::string& path, const InputLimits& limits) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0)
    throw InputFileError(path + ": cannot open the " + limits.kind + ": " + std::strerror(errno));
  check_status(path, st, limits);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) throw InputFileError(path + ": cannot open the " + limits.kind + ": " + std::strerror(errno));
  // The path may have been replaced since the stat(): the descriptor is what counts.
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw InputFileError(path + ": cannot open the " + limits.kind + ": " + std::strerror(e));
  }
  try {
    check_status(path, st, limits);
  } catch (...) {
    ::close(fd);
    throw;
  }
  return fd;
}

}  // namespace

void check_input_file(const std::string& path, const InputLimits& limits) { ::close(open_checked(path, limits)); }

InputFile::InputFile(std::string path, const InputLimits& limits) : path_(std::move(path)), limits_(limits) {
  const int fd = open_checked(path_, limits_);
  // A regular file: reads never block, so the flag can go (stdio keeps it otherwise).
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  file_ = ::fdopen(fd, "rb");
  if (!file_) {
    const int e = errno;
    ::close(fd);
    throw InputFileError(path_ + ": cannot open the " + limits_.kind + ": " + std::strerror(e));
  }
}

InputFile::~InputFile() {
  if (file_) std::fclose(file_);
}

void InputFile::fail(const std::string& why) const { throw InputFileError(path_ + ": " + why); }

int InputFile::get() {
  const int c = getc_unlocked(file_);
  if (c == EOF) {
    if (std::ferror(file_)) fail(std::string("cannot read the ") + limits_.kind + ": " + std::strerror(errno));
    return EOF;
  }
  if (++bytes_ > limits_.max_bytes)
    fail(std::string("grew past ") + size_words(limits_.max_bytes) + " while read; a " + limits_.kind +
         " is read up to that");
  return c;
}

std::string InputFile::read_all() {
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const size_t n = std::fread(buf, 1, sizeof buf, file_);
    if (n == 0) {
      if (std::ferror(file_)) fail(std::string("cannot read the ") + limits_.kind + ": " + std::strerror(errno));
      return text;
    }
    bytes_ += n;
    if (bytes_ > limits_.max_bytes)
      fail(std::string("grew past ") + size_words(limits_.max_bytes) + " while read; a " + limits_.kind +
           " is read up to that");
    text.append(buf, n);
  }
}

bool InputFile::read_line(std::string& line) {
  line.clear();
  int c = get();
  if (c == EOF) return false;
  ++line_no_;
  for (; c != EOF && c != '\n'; c = get()) {
    if (limits_.max_line != 0 && line.size() >= limits_.max_line)
      throw InputFileError(path_ + ":" + std::to_string(line_no_) + ": line longer than " +
                           std::to_string(limits_.max_line) + " bytes (a " + limits_.kind +
                           "'s lines are read up to that)");
    line.push_back(char(c));
  }
  return true;
}

}  // namespace rs
