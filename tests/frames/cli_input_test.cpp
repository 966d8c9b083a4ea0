// Hostile inputs through the rastersim program, run as a user runs it: a
// device, a FIFO or a folder where a triangle file, scene file or texture
// image is expected; volume textures; OpenImageIO's pseudo-files; Gray-Scott
// textures over their work bound; and a stop signal while a texture is made.
// Each ends with exit 1 (or the signal), a message naming the file and line
// or key and why, and nothing left in the folder the run was to write into.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "../cli_run.hpp"
#include "../test_files.hpp"

namespace rs::test {
namespace {

namespace fs = std::filesystem;


// The DDS header of a w x h x depth RGBA8 texture (depth > 1: a volume) and its texels.
std::string dds_bytes(uint32_t w, uint32_t h, uint32_t depth) {
  std::string b = "DDS ";
  auto u32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) b.push_back(char((v >> (8 * i)) & 0xFFu));
  };
  for (uint32_t v : {124u, 0x1u | 0x2u | 0x4u | 0x1000u | (depth > 1 ? 0x800000u : 0u), h, w, w * 4, depth, 1u}) u32(v);
  for (int i = 0; i < 11; ++i) u32(0);
  for (uint32_t v : {32u, 0x41u, 0u, 32u, 0x00FF0000u, 0x0000FF00u, 0x000000FFu, 0xFF000000u}) u32(v);
  for (uint32_t v : {0x1000u | (depth > 1 ? 0x8u : 0u), depth > 1 ? 0x200000u : 0u, 0u, 0u, 0u}) u32(v);
  b.append(size_t(w) * h * depth * 4, '\x7f');
  return b;
}

// A scene file whose one texture, used by its sphere, is `texture` (a JSON object).
std::string scene_with(const std::string& texture) {
  return R"({ "camera": { "eye": [0, 0, 3] }, "textures": [ )" + texture +
         R"( ], "objects": [ { "geometry": { "sphere": {} }, "texture": { "index": 0 } } ] })";
}

// A triangle file whose texture 0 is `texture_words`, and one textured triangle.
std::string triangles_with(const std::string& texture_words) {
  return "viewport 16 16\n"
         "texture 0 " + texture_words + "\n"
         "draw tex=replace texture=0\n"
         "tri -1 -1 0 1 1 -1 0 1 0 1 0 1 uv 0 0 1 0 0.5 1\n";
}

class InputCli : public ::testing::Test {
 protected:
  TempDir tmp;
  fs::path in = tmp.path() / "in";
  fs::path work = tmp.path() / "work";
  void SetUp() override {
    fs::create_directories(in);
    fs::create_directories(work);
  }
  // `args` refused: exit 1, each of `names` in the message, and nothing in work/.
  void expect_refused(const std::string& args, const std::vector<std::string>& names) {
    SCOPED_TRACE(args);
    const Cmd r = rastersim(args + " --out " + q((work / "out").string()));
    EXPECT_EQ(r.code, 1) << r.out;
    for (const std::string& n : names) EXPECT_NE(r.out.find(n), std::string::npos) << "'" << n << "' not in:\n" << r.out;
    EXPECT_EQ(names_in(work), std::set<std::string>{}) << r.out;
  }
};

// A device or a FIFO as an input is refused before it is read:
// /dev/zero grew the memory without bound as a triangle file and hung as a
// texture; a FIFO no one writes would block the open.
TEST_F(InputCli, InputsThatAreNotFilesAreRefused) {
  const std::string fifo = (in / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  expect_refused("render --triangles /dev/zero", {"/dev/zero: is a character device, not a regular file"});
  expect_refused("render --triangles " + q(fifo), {fifo + ": is a FIFO, not a regular file"});
  // (A folder as --triangles is refused by the option's own check, as bad usage.)
  const std::string tri = write_file(in / "zero_tex.tri", triangles_with("file /dev/zero"));
  expect_refused("render --triangles " + q(tri), {tri + ":2: /dev/zero: is a character device, not a regular file"});
  const std::string fifo_tri = write_file(in / "fifo_tex.tri", triangles_with("file " + fifo));
  expect_refused("render --triangles " + q(fifo_tri), {fifo_tri + ":2: " + fifo + ": is a FIFO"});
  const std::string scene = write_file(in / "zero_tex.json", scene_with(R"({ "file": "/dev/zero" })"));
  expect_refused("render --scene " + q(scene),
                 {scene + ": textures[0].file: /dev/zero: is a character device, not a regular file"});
  // A scene file's own path: the FIFO (given a .json name through a link).
  fs::create_symlink(fifo, in / "fifo.json");
  expect_refused("render --scene " + q((in / "fifo.json").string()), {"fifo.json: is a FIFO, not a regular file"});
  // A triangle file's line past 64 KiB, at its line.
  const std::string long_line = write_file(in / "long.tri", "viewport 8 8\n" + std::string(70000, ' ') + "\n");
  expect_refused("render --triangles " + q(long_line), {long_line + ":2: line longer than 65536 bytes"});
}

// A volume texture overflowed the loader's buffer (heap corruption, a
// crash or a hang), through OpenImageIO's DDS reader, which also does not
// come back from some small malformed files: a .dds texture is refused by
// its name, from a triangle file and from a scene file, at its line or key.
// OpenImageIO's null reader, named as such a volume, is no file: refused
// before OpenImageIO sees it. The same texels as a PPM render.
TEST_F(InputCli, VolumeTexturesAreRefusedAtTheirLineOrKey) {
  const std::string volume = write_file(in / "volume.dds", dds_bytes(4, 4, 64));
  const std::string why = ": not a file name rastersim reads as an image (it reads .png, .jpg, .jpeg, .tif, .tiff, "
                          ".tga, .bmp, .ppm, .pgm, .pbm, .pnm)";
  const std::string tri = write_file(in / "volume.tri", triangles_with("file volume.dds"));
  expect_refused("render --triangles " + q(tri), {tri + ":2: texture " + volume + why});
  const std::string scene = write_file(in / "volume.json", scene_with(R"({ "file": "volume.dds" })"));
  expect_refused("render --scene " + q(scene), {scene + ": textures[0].file: texture " + volume + why});

  const std::string null_name = (in / "v.null?RES=4x4x4096&CHANNELS=4").string();
  const std::string null_tri = write_file(in / "null.tri", triangles_with("file " + null_name));
  expect_refused("render --triangles " + q(null_tri),
                 {null_tri + ":2: " + null_name + ": cannot open the texture image: No such file"});
  // (A scene file names the missing file at its key before any texture is made.)
  const std::string null_scene = write_file(in / "null.json", scene_with(R"({ "file": ")" + null_name + R"(" })"));
  expect_refused("render --scene " + q(null_scene), {null_scene + ": textures[0].file: ", "v.null?RES=4x4x4096"});
  std::string ppm = "P6\n4 4\n255\n";
  ppm.append(48, '\x7f');
  write_file(in / "flat.ppm", ppm);
  const std::string flat = write_file(in / "flat.tri", triangles_with("file flat.ppm"));
  const Cmd ok = rastersim("render --triangles " + q(flat) + " --engine model --quiet --out " + q((work / "ok").string()));
  EXPECT_EQ(ok.code, 0) << ok.out;
}

// A Gray-Scott texture of more than 2^31 texel steps (2048 x 2048 for
// 1,000,000 steps was about an hour and a half of CPU) is refused before it
// is made, from a triangle file and a scene file.
TEST_F(InputCli, GrayScottWorkIsBounded) {
  const std::string tri =
      write_file(in / "gs.tri", triangles_with("gray_scott 11 0.03 0.06 1 0.5 1 1000000 1 ff000000 ffffffff"));
  expect_refused("render --triangles " + q(tri),
                 {tri + ":2: gray_scott of 2048 x 2048 texels and 1000000 steps is 4194304000000 texel steps, more "
                        "than the 2147483648 (2^31) a texture may take"});
  const std::string scene =
      write_file(in / "gs.json", scene_with(R"({ "gray_scott": { "log2_size": 10, "steps": 2049 } })"));
  expect_refused("render --scene " + q(scene),
                 {scene + ": textures[0].gray_scott: gray_scott of 1024 x 1024 texels and 2049 steps"});
}

// SIGTERM while textures are made stops the run at once: exit by the
// signal (143), the program's own message, nothing left (no --out folder,
// no hidden staging folder). The file asks for eight textures of 2^31 texel
// steps each (10 to 20 s of CPU at 0.8 to 1.2 ns a texel step): the signal
// comes once the program has used 1.5 s of CPU (past its start-up, inside
// the first texture), and a run still alive 5 s after it is killed (exit
// 137), as one that looked at the signal only after its textures was.
TEST_F(InputCli, AStopSignalEndsTextureSynthesis) {
  std::string text = "viewport 16 16\n";
  for (int i = 0; i < 8; ++i)
    text += "texture " + std::to_string(i) + " gray_scott 10 0.0367 0.0649 1 0.5 1 2048 " + std::to_string(100 + i) +
            " ff000000 ffffffff\n";
  text += "tri -1 -1 0 1 1 -1 0 1 0 1 0 1\n";
  const std::string tri = write_file(in / "slow.tri", text);
  // The watcher signals the shell's own pid, which exec hands to rastersim;
  // it leaves the pipe (so that the run's end is not waited for past it) and
  // ends when the run does.
  const std::string watcher =
      "{ i=0; until [ \"$(cut -d' ' -f14 /proc/$$/stat 2>/dev/null || echo 0)\" -gt 150 ]; do "
      "i=$((i+1)); [ $i -gt 1200 ] && break; sleep 0.05; done; kill -TERM $$; "
      "i=0; while kill -0 $$ 2>/dev/null; do i=$((i+1)); [ $i -gt 50 ] && kill -KILL $$; sleep 0.1; done; "
      "} </dev/null >/dev/null 2>&1 &";
  const std::string script = watcher + " exec " + q(RASTERSIM_EXE) + " render --triangles " + q(tri) + " --out " +
                             q((work / "killed").string()) + " 2>&1";
  const Cmd r = run_program("sh", "-c " + q(script));
  EXPECT_EQ(r.code, 128 + 15) << r.out;
  EXPECT_NE(r.out.find("stopped by SIGTERM; no output written"), std::string::npos) << r.out;
  EXPECT_EQ(names_in(work), std::set<std::string>{}) << r.out;
}

}  // namespace
}  // namespace rs::test
