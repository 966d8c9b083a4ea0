// What the fuzz targets share. The loaders take paths, as rastersim's users
// give them: each input is written to a file in a private folder (in memory,
// /dev/shm, where there is one), which also holds the few files an input may
// name (a texture image, an OBJ mesh), and the loader reads it from there.
//
// Guards: an input that would make a loader read outside that folder, or ask
// for far more work than a fuzz run can give each input, is refused before the
// loader sees it (LLVMFuzzerTestOneInput returns -1: not kept in the corpus).
// Each guard says whether it only keeps the run fast or stands in for a limit
// the loader does not yet enforce.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unistd.h>

namespace rs::fuzz {

// The private folder, made on first use and removed when the program exits
// normally (a crash leaves it behind, with the input that crashed).
inline const std::filesystem::path& work_dir() {
  struct Dir {
    std::filesystem::path path;
    Dir() {
      const char* base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : std::getenv("TMPDIR");
      std::string templ = std::string(base ? base : "/tmp") + "/rastersim-fuzz-XXXXXX";
      if (!mkdtemp(templ.data())) throw std::runtime_error("cannot make a folder from " + templ);
      path = templ;
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

// Writes `size` bytes at `data` to the file `name` of work_dir(); returns its path.
inline std::string write_file(std::string_view name, const void* data, size_t size) {
  const std::filesystem::path p = work_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), std::streamsize(size));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + p.string());
  return p.string();
}
inline std::string write_file(std::string_view name, std::string_view text) {
  return write_file(name, text.data(), text.size());
}

// A 4 x 4 RGB image (binary PPM) any input may name as "t.ppm": the texture
// file of the seeds.
inline std::string texture_ppm() {
  std::string s = "P6\n4 4\n255\n";
  for (int i = 0; i < 16; ++i) s += {char(i * 16), char(255 - i * 16), char((i & 1) * 255)};
  return s;
}

// A tetrahedron (OBJ) any input may name as "m.obj": the mesh file of the seeds.
inline constexpr std::string_view kMeshObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
    "f 1/1/1 3/3/1 2/2/1\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

// Puts t.ppm and m.obj into work_dir() (once).
inline void put_named_files() {
  static const bool done = [] {
    write_file("t.ppm", texture_ppm());
    write_file("m.obj", kMeshObj);
    return true;
  }();
  (void)done;
}

// The cell-steps a fuzz input may ask a Gray-Scott texture for (a 64 x 64
// texture of 1024 steps): keeps each input to milliseconds.
inline constexpr double kGrayScottBudget = 64.0 * 64.0 * 1024.0;

// fuzz_texture's file extensions, picked by an input's first byte: the
// formats a texture plausibly comes in. Left out: video (ffmpeg), camera raw,
// OpenVDB and DICOM (not textures; slow libraries), null (reads its name, not
// its bytes), term (writes only).
inline constexpr const char* kTextureExtensions[] = {
    "png", "tga", "ppm", "pgm", "pfm", "bmp", "dds", "hdr", "tif", "jpg", "exr", "gif",
    "psd", "sgi", "ico", "iff", "rla", "pic", "fits", "dpx", "cin", "webp", "jp2", "heic"};

}  // namespace rs::fuzz
