// Opening the files a run reads: triangle files, scene files, OBJ meshes and
// texture images.
//
// A path given as an input must name a regular file (after following
// symlinks): a FIFO, a device (/dev/zero, a terminal), a socket or a folder
// is refused before a byte is read, and without blocking (a FIFO is never
// opened for reading, which would wait for a writer). The file's size is
// bounded per kind, and a line-oriented reader bounds its line length, so
// that no input makes the host's memory or time grow without limit. The
// limits are stated with each kind below and in docs/files.md ("Bounds on
// what is read").
//
// Where a library opens the file itself (OpenImageIO, tinyobjloader),
// check_input_file() runs first; the file could be replaced between the
// check and the library's open, which the check does not try to prevent (the
// inputs are the user's own files, not an attacker's).
#pragma once

#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rs {

// What a kind of input may be: its name in messages and its bounds.
struct InputLimits {
  const char* kind;       // "triangle file", "scene file", ...
  uint64_t max_bytes;     // the largest file accepted
  uint64_t max_line = 0;  // the longest line a line reader accepts, 0 for no line reader
};

inline constexpr uint64_t kMiB = uint64_t(1) << 20;
// A triangle file: 512 MiB (about 3 million triangles with colours at ~170
// bytes a line), lines up to 64 KiB (the longest 'tri' line, every
// attribute group at full precision, is under 2 KiB).
inline constexpr InputLimits kTriangleFileInput{"triangle file", 512 * kMiB, 64 * 1024};
// A scene file: 16 MiB of JSON (scenes name meshes and images by path; the
// built-in ones are a few KiB).
inline constexpr InputLimits kSceneFileInput{"scene file", 16 * kMiB};
// An OBJ mesh: 512 MiB, as a triangle file (tinyobjloader reads its lines;
// the file's size bounds them).
inline constexpr InputLimits kMeshFileInput{"mesh file", 512 * kMiB};
// A texture image: 96 MiB, what the largest texture (2048 x 2048, RGBA)
// takes stored uncompressed in 32-bit floats (64 MiB) with a mip chain
// (a third more) and headers.
inline constexpr InputLimits kImageFileInput{"texture image", 96 * kMiB};

// A path that cannot be read as an input; the message names the path and why
// ("PATH: is a character device, not a regular file"; "PATH:LINE: ..." for a
// line too long).
struct InputFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Refuses `path` unless it names a regular file of at most limits.max_bytes
// that can be opened for reading (the open and the close are the check).
void check_input_file(const std::string& path, const InputLimits& limits);

// An input file open for reading, checked as check_input_file() does, read
// whole or line by line within its limits. The size is also enforced while
// reading (a file that grows after the check is cut off with an error, not
// read on).
class InputFile {
 public:
  InputFile(std::string path, const InputLimits& limits);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // The whole file (what is left of it).
  std::string read_all();
  // The next line without its '\n' (a final line without one included);
  // false at the end of the file. Refuses a line longer than limits.max_line.
  bool read_line(std::string& line);
  // The number of the line read_line() returned last (1 for the first).
  uint64_t line_no() const { return line_no_; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& why) const;
  int get();  // the next byte, EOF at the end; counts the bytes read

  std::string path_;
  InputLimits limits_;
  std::FILE* file_ = nullptr;
  uint64_t bytes_ = 0;
  uint64_t line_no_ = 0;
};

}  // namespace rs
