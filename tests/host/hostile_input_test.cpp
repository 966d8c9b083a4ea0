// Inputs a hostile user gives the host: paths that are not regular files
// (devices, FIFOs, sockets, folders), files and lines over their bounds,
// texture images the texture unit cannot take (volumes), Gray-Scott textures
// over their work bound, and a stop request during a long host step. Each is
// refused with the path (and line or key) and why, or stops with Interrupted,
// before anything is read or made that cannot be bounded.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../test_files.hpp"
#include "host/input_file.hpp"
#include "host/polygon_mesh.hpp"
#include "host/reaction_diffusion.hpp"
#include "host/scene_file.hpp"
#include "host/stop.hpp"
#include "host/texture.hpp"
#include "host/triangle_file.hpp"

namespace rs {
namespace {

namespace fs = std::filesystem;
using test::names_in;
using test::read_file;
using test::TempDir;
using test::write_file;

// A DDS file of w x h x depth RGBA8 texels, uncompressed: the 128-byte
// header (magic, DDS_HEADER, DDS_PIXELFORMAT) written field by field, and
// the texels. depth > 1 makes it a volume texture (DDSD_DEPTH, DDSCAPS2_VOLUME).
std::string dds_bytes(uint32_t w, uint32_t h, uint32_t depth) {
  std::string b;
  auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(char((v >> (8 * i)) & 0xFFu));
  };
  b += "DDS ";
  u32(124);                                                    // dwSize
  u32(0x1 | 0x2 | 0x4 | 0x1000 | (depth > 1 ? 0x800000 : 0));  // CAPS HEIGHT WIDTH PIXELFORMAT [DEPTH]
  u32(h);
  u32(w);
  u32(w * 4);  // dwPitchOrLinearSize
  u32(depth > 1 ? depth : 0);
  u32(1);  // dwMipMapCount
  for (int i = 0; i < 11; ++i) u32(0);
  u32(32);    // DDS_PIXELFORMAT: dwSize
  u32(0x41);  // DDPF_RGB | DDPF_ALPHAPIXELS
  u32(0);     // dwFourCC
  u32(32);    // dwRGBBitCount
  u32(0x00FF0000u);
  u32(0x0000FF00u);
  u32(0x000000FFu);
  u32(0xFF000000u);
  u32(0x1000 | (depth > 1 ? 0x8 : 0));  // DDSCAPS_TEXTURE [| COMPLEX]
  u32(depth > 1 ? 0x200000 : 0);        // DDSCAPS2_VOLUME
  for (int i = 0; i < 3; ++i) u32(0);
  for (uint32_t i = 0; i < w * h * depth; ++i) u32(0xFF000000u | (i * 0x010203u & 0xFFFFFFu));
  return b;
}

// A 4 x 4 RGB PPM whose texel 1 is (1, 2, 3), the others (9, 9, 9).
std::string flat_ppm() {
  std::string b = "P6\n4 4\n255\n";
  for (int i = 0; i < 16; ++i) b += i == 1 ? std::string("\x01\x02\x03", 3) : std::string(3, '\x09');
  return b;
}

// An AF_UNIX socket bound at `path` (closed again: the node stays).
void make_socket(const std::string& path) {
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(s, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof a.sun_path);
  std::strcpy(a.sun_path, path.c_str());
  ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a), 0) << std::strerror(errno);
  ::close(s);
}

template <typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

// Sets the stop request for the scope of a test, and clears it after.
struct StopRequested {
  StopRequested() { stop_signal = SIGTERM; }
  ~StopRequested() { stop_signal = 0; }
};

class HostileInput : public ::testing::Test {
 protected:
  TempDir tmp;
  std::string fifo = tmp.file("fifo");
  std::string sock = tmp.file("sock");
  void SetUp() override {
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    make_socket(sock);
  }
};

// Every kind of path that is not a regular file, refused by the check and by
// each loader with the path and what it is. A FIFO no one writes would block
// an open for reading: the test would hang, not fail, if it were opened so.
TEST_F(HostileInput, NonRegularFilesAreRefusedBeforeAnyRead) {
  fs::create_symlink("/dev/zero", tmp.path() / "zero_link");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"/dev/zero", "is a character device, not a regular file"},
      {fifo, "is a FIFO, not a regular file"},
      {sock, "is a socket, not a regular file"},
      {tmp.path().string(), "is a folder, not a regular file"},
      {tmp.file("zero_link"), "is a character device"},  // the link is followed
      {tmp.file("missing"), "No such file or directory"},
  };
  for (const auto& [path, why] : cases) {
    SCOPED_TRACE(path);
    const std::string checked = message_of([&] { check_input_file(path, kTriangleFileInput); });
    EXPECT_EQ(checked.rfind(path + ": ", 0), 0u) << checked;
    EXPECT_NE(checked.find(why), std::string::npos) << checked;
    for (const std::string& m :
         {message_of([&] { read_triangle_file(path); }), message_of([&] { load_scene_file(path); }),
          message_of([&] { PolygonMesh mesh(path); }), message_of([&] { host::load_texture(path); })}) {
      EXPECT_NE(m.find(path), std::string::npos) << m;
      EXPECT_NE(m.find(why), std::string::npos) << m;
    }
  }
  EXPECT_THROW(read_triangle_file("/dev/zero"), InputError);
  EXPECT_THROW(load_scene_file(fifo), SceneFileError);
  EXPECT_THROW(PolygonMesh{"/dev/zero"}, MeshError);
  EXPECT_THROW(host::load_texture(sock), host::TextureError);
  // OpenImageIO's pseudo-files (its null reader) name no file: refused as such.
  const std::string null_reader = tmp.file("volume.null?RES=4x4x4096&CHANNELS=4");
  const std::string m = message_of([&] { host::load_texture(null_reader); });
  EXPECT_NE(m.find(null_reader + ": cannot open the texture image: No such file"), std::string::npos) << m;
}

TEST_F(HostileInput, SizesAndLinesAreBounded) {
  const InputLimits small{"test file", 64, 8};
  const std::string ok = write_file(tmp.path() / "ok", "12345678\nabc\nlast");
  InputFile f(ok, small);
  std::string line;
  std::vector<std::string> lines;
  while (f.read_line(line)) lines.push_back(line);
  EXPECT_EQ(lines, (std::vector<std::string>{"12345678", "abc", "last"}));
  EXPECT_EQ(InputFile(ok, small).read_all(), "12345678\nabc\nlast");

  const std::string big = write_file(tmp.path() / "big", std::string(65, 'x'));
  std::string m = message_of([&] { check_input_file(big, small); });
  EXPECT_EQ(m, big + ": 65 bytes; a test file is read up to 64 bytes") << m;
  m = message_of([&] { InputFile(big, small).read_all(); });
  EXPECT_EQ(m, big + ": 65 bytes; a test file is read up to 64 bytes") << m;

  const std::string long_line = write_file(tmp.path() / "long", "short\n123456789\n");
  m = message_of([&] {
    InputFile g(long_line, small);
    while (g.read_line(line)) {
    }
  });
  EXPECT_EQ(m, long_line + ":2: line longer than 8 bytes (a test file's lines are read up to that)");

  // The stated limits: a triangle file's line of 64 KiB and one byte is refused at its line.
  const std::string tri = write_file(tmp.path() / "long.tri", "viewport 8 8\n#" + std::string(64 * 1024, 'x') + "\n");
  m = message_of([&] { read_triangle_file(tri); });
  EXPECT_EQ(m.rfind(tri + ":2: line longer than 65536 bytes", 0), 0u) << m;
  EXPECT_EQ(kTriangleFileInput.max_bytes, 512 * kMiB);
  EXPECT_EQ(kSceneFileInput.max_bytes, 16 * kMiB);
  EXPECT_EQ(kMeshFileInput.max_bytes, 512 * kMiB);
  EXPECT_EQ(kImageFileInput.max_bytes, 96 * kMiB);
  // A scene file past its bound (a sparse file: no disk used) is refused before it is read.
  const fs::path huge = tmp.path() / "huge.json";
  write_file(huge, "{}");
  fs::resize_file(huge, 16 * kMiB + 1);
  m = message_of([&] { load_scene_file(huge.string()); });
  EXPECT_EQ(m, huge.string() + ": 16777217 bytes; a scene file is read up to 16 MiB") << m;
}

// A DDS volume texture (depth 64) overflowed the 2D buffer it was read
// into, and OpenImageIO's DDS reader does not come back from some small
// malformed files: a .dds texture is refused by its name, flat or volume,
// before OpenImageIO sees it. A PPM of the same texels loads.
TEST_F(HostileInput, VolumeTexturesAreRefused) {
  const std::string refused = ": not a file name rastersim reads as an image (it reads .png, .jpg, .jpeg, .tif, "
                              ".tiff, .tga, .bmp, .ppm, .pgm, .pbm, .pnm)";
  for (const uint32_t depth : {64u, 1u}) {
    const std::string dds = write_file(tmp.path() / "volume.dds", dds_bytes(4, 4, depth));
    EXPECT_EQ(message_of([&] { host::load_texture(dds); }), "texture " + dds + refused);
  }
  const std::string ppm = write_file(tmp.path() / "flat.ppm", flat_ppm());
  const host::Texture t = host::load_texture(ppm);
  EXPECT_EQ(t.log2_w, 2);
  EXPECT_EQ(t.log2_h, 2);
  EXPECT_EQ(t.levels[0].at(1, 0), 0xFF030201u);  // texel 1: R 1, G 2, B 3, opaque
}

// What the texture fuzz target found in OpenImageIO's rarer readers: its
// ICO reader writes past its buffer on a 32-bit icon, its IFF reader frees
// what it did not allocate, an OpenEXR header makes it allocate gigabytes.
// A file is read by its extension's reader alone: under its own name it is
// refused by the name; under a PNG's the PNG reader refuses it, and no
// other reader is tried (under ASan, build-asan, any of them would fail).
TEST_F(HostileInput, OnlyTheExtensionsReaderSeesATexture) {
  for (const char* file : {"ico_32bit_4x4.ico", "iff_bad_free.iff", "exr_huge_header.exr", "dds_volume_4x4x4.dds",
                           "dds_truncated_4x4.dds", "dds_no_return_4x4.dds"}) {
    std::ifstream in(std::string(RS_FUZZ_REGRESSIONS) + "/texture/" + file, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    ASSERT_GT(bytes.size(), 22u) << file;
    const std::string name = file;
    const std::string own = write_file(tmp.path() / ("image" + name.substr(name.rfind('.'))), bytes.substr(1));
    EXPECT_EQ(message_of([&] { host::load_texture(own); }),
              "texture " + own + ": not a file name rastersim reads as an image (it reads .png, .jpg, .jpeg, "
                                 ".tif, .tiff, .tga, .bmp, .ppm, .pgm, .pbm, .pnm)");
    const std::string as_png = write_file(tmp.path() / "image.png", bytes.substr(1));
    const std::string m = message_of([&] { host::load_texture(as_png); });
    EXPECT_EQ(m.rfind("cannot read texture " + as_png + ": ", 0), 0u) << m;
  }
}

// The truncated PNG the texture fuzz target found: OpenImageIO's PNG
// reader leaks when libpng reads past the end. Refused by its chunks, under
// its own name and under a JPEG's; the same file made whole by an IEND
// chunk gets as far as the PNG reader's own refusal (its IHDR's CRC).
TEST_F(HostileInput, TruncatedPngFilesAreRefusedBeforeOpenImageIoReadsThem) {
  std::ifstream in(std::string(RS_FUZZ_REGRESSIONS) + "/texture/png_truncated_chunk.png", std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  ASSERT_GT(bytes.size(), 9u);
  for (const char* name : {"short.png", "short.jpg"}) {
    const std::string png = write_file(tmp.path() / name, bytes.substr(1));
    EXPECT_EQ(message_of([&] { host::load_texture(png); }),
              "texture " + png + " is a truncated PNG file (a chunk runs past its end, or no IEND)");
  }
  const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  const std::string whole = write_file(tmp.path() / "whole.png", bytes.substr(1, 8 + 25) + iend);
  const std::string m = message_of([&] { host::load_texture(whole); });
  EXPECT_EQ(m.find("truncated"), std::string::npos) << m;
  EXPECT_NE(m.find("cannot read texture " + whole), std::string::npos) << m;
}

// An OBJ's mtllib line is never opened: naming /dev/zero (read for ever)
// or a FIFO (blocks) loads the mesh at once, with a warning naming it.
TEST_F(HostileInput, MeshMaterialLibrariesAreNotRead) {
  const std::string fifo = (tmp.path() / "materials.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string obj = write_file(tmp.path() / "tri.obj", "mtllib /dev/zero\nmtllib " + fifo +
                                                                 "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  PolygonMesh mesh;
  mesh.Load(obj);
  EXPECT_EQ(mesh.triangle_count(), 1u);
  EXPECT_NE(mesh.warnings().find("material library /dev/zero not read"), std::string::npos) << mesh.warnings();
  EXPECT_NE(mesh.warnings().find("material library " + fifo + " not read"), std::string::npos) << mesh.warnings();
}

TEST_F(HostileInput, GrayScottWorkIsBounded) {
  EXPECT_EQ(host::kGrayScottMaxTexelSteps, uint64_t(1) << 31);
  const std::string m = message_of(
      [&] { host::gray_scott_texture(11, host::gray_scott_spots(1, 513), 0xFF000000u, 0xFFFFFFFFu); });
  EXPECT_EQ(m, "gray_scott of 2048 x 2048 texels and 513 steps is 2151677952 texel steps, more than the 2147483648 "
               "(2^31) a texture may take: fewer steps or a smaller size");
  // From a triangle file, at its line; from a scene file, at its key.
  const std::string tri = write_file(tmp.path() / "gs.tri",
                                     "viewport 8 8\n"
                                     "texture 0 gray_scott 11 0.03 0.06 1 0.5 1 1000000 1 ff000000 ffffffff\n");
  const std::string tm = message_of([&] { read_triangle_file(tri); });
  EXPECT_EQ(tm.rfind(tri + ":2: gray_scott of 2048 x 2048 texels and 1000000 steps", 0), 0u) << tm;
  const std::string scene = R"({
    "camera": { "eye": [0, 0, 3], "lookat": [0, 0, 0], "up": [0, 1, 0], "fov": 60 },
    "textures": [ { "gray_scott": { "log2_size": 11, "steps": 1000000 } } ],
    "objects": [ { "geometry": { "sphere": {} }, "texture": { "index": 0 } } ] })";
  const std::string sm = message_of([&] { instantiate(parse_scene_file(scene, "gs.json", "."), 0.0, 16, 16, "gs.json"); });
  EXPECT_NE(sm.find("gs.json: textures[0].gray_scott: gray_scott of 2048 x 2048 texels and 1000000 steps"),
            std::string::npos)
      << sm;
  // Within the bound: made.
  EXPECT_EQ(host::gray_scott_texture(4, host::gray_scott_spots(1, 10), 0xFF000000u, 0xFFFFFFFFu).log2_w, 4);
}

// A stop request is seen inside the long host steps, and passes through the
// loaders' error handling as Interrupted (not as an error of the input).
TEST_F(HostileInput, StopRequestsReachHostSteps) {
  host::GrayScottField f = host::gray_scott_seed(16, 16, 1);
  const std::string flat = write_file(tmp.path() / "flat.ppm", flat_ppm());
  const std::string tri = write_file(tmp.path() / "gs.tri",
                                     "viewport 8 8\n"
                                     "texture 0 gray_scott 4 0.03 0.06 1 0.5 1 10 77 ff000000 ffffffff\n");
  const std::string scene = R"({
    "camera": { "eye": [0, 0, 3], "lookat": [0, 0, 0], "up": [0, 1, 0], "fov": 60 },
    "textures": [ { "gray_scott": { "log2_size": 4, "steps": 10, "seed": 78 } } ],
    "objects": [ { "geometry": { "sphere": {} }, "texture": { "index": 0 } } ] })";
  {
    const StopRequested stop;
    EXPECT_THROW(host::gray_scott_run(f, host::gray_scott_spots(), 1), Interrupted);
    EXPECT_THROW(host::load_texture(flat), Interrupted);
    EXPECT_THROW(read_triangle_file(tri), Interrupted);
    EXPECT_THROW(instantiate(parse_scene_file(scene, "gs.json", "."), 0.0, 16, 16, "gs.json"), Interrupted);
  }
  // Without the request, the same run.
  EXPECT_NO_THROW(host::gray_scott_run(f, host::gray_scott_spots(), 1));
  EXPECT_NO_THROW(read_triangle_file(tri));
}

// The progress of a synthesis reaches the hook, step by step, up to the total.
TEST_F(HostileInput, GrayScottReportsProgress) {
  static std::vector<uint64_t> seen;
  seen.clear();
  host_progress = [](const char* what, uint64_t done, uint64_t total) {
    if (std::string(what) == "gray_scott" && total == 5) seen.push_back(done);
  };
  host::GrayScottField f = host::gray_scott_seed(8, 8, 1);
  host::gray_scott_run(f, host::gray_scott_spots(), 5);
  host_progress = nullptr;
  EXPECT_EQ(seen, (std::vector<uint64_t>{0, 1, 2, 3, 4, 5}));
}

}  // namespace
}  // namespace rs
