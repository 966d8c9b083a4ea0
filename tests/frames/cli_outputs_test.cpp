// What rastersim's outputs may touch, run as a user runs the program: no
// output replaces a device node, a FIFO, a socket, a symbolic link or a file
// the run reads (under any name), in render, animate, report and bench;
// a second stop signal leaves no staging behind; animate keeps render's
// output promise and takes scene files; bench takes comma lists and checks
// its --json file first; `bench --help` and `animate --help` list their
// options. Each test checks the exact set of files left.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../cli_run.hpp"
#include "frames_common.hpp"

namespace rs::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// A socket file at `p` (bound, then closed: the file stays).
void make_socket(const fs::path& p) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  ASSERT_LT(p.string().size(), sizeof a.sun_path);
  std::strcpy(a.sun_path, p.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0) << std::strerror(errno);
  ::close(fd);
}

// A 4 x 4 RGB PNG, a texture image.
void write_png(const fs::path& p) {
  std::vector<uint8_t> px(4 * 4 * 3);
  for (size_t k = 0; k < px.size(); ++k) px[k] = uint8_t(k * 5);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
  OIIO::ImageSpec spec(4, 4, 3, OIIO::TypeDesc::UINT8);
  ASSERT_TRUE(out && out->open(p.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, px.data()) &&
              out->close());
}

const std::string kTriangles = "viewport 64 48\ntri -0.5 -0.5 0 1 0.5 -0.5 0 1 0 0.5 0 1\n";

// Inputs in in/, outputs in work/ (so that whatever a run leaves shows). The
// temporary directory of the runs is tmp/ (a device's staging goes there).
class OutputsCli : public ::testing::Test {
 protected:
  TempDir root;
  fs::path in = root.path() / "in", work = root.path() / "work", tmp = root.path() / "tmp";
  void SetUp() override {
    fs::create_directories(in);
    fs::create_directories(work);
    fs::create_directories(tmp);
  }
  void TearDown() override { EXPECT_EQ(names_in(tmp), std::set<std::string>{}) << "staging left in TMPDIR"; }
  Cmd run(const std::string& args) const {
    return finish(::popen(("TMPDIR=" + q(tmp.string()) + " " + q(RASTERSIM_EXE) + " " + args + " 2>&1").c_str(), "r"));
  }
  std::string w(const std::string& name) const { return q((work / name).string()); }
};

// ---- Device nodes, FIFOs, sockets

// A device node is written into, never replaced: after --dump-triangles,
// --wave and bench --json into a copy of /dev/null, it is the same
// character device.
TEST_F(OutputsCli, ADeviceIsWrittenIntoNeverReplaced) {
  if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
  const fs::path dev = work / "null";
  ASSERT_EQ(::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0) << std::strerror(errno);
  const std::string base = "render --scene fan --size 32x32 --quiet --out " + w("out");
  Cmd r = run(base + " --dump-triangles " + w("null"));
  EXPECT_EQ(r.code, 0) << r.out;
  r = run(base + " --engine rtl --wave " + w("null") + " --wave-cycles 0:20");
  EXPECT_EQ(r.code, 0) << r.out;
  r = run("bench --scenes fan --width 16 --height 16 --memory-size 0 --json " + w("null"));
  EXPECT_EQ(r.code, 0) << r.out;
  const struct stat st = lstat_of(dev);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced";
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
  // The trace's save file is a file of its own beside it (null.gtkw).
  EXPECT_EQ(names_in(work), (std::set<std::string>{"null", "null.gtkw", "out"}));
}

// A FIFO or a socket as an output is refused before anything is read or run
// (the malformed triangle file is never reached), naming the path and what it
// is; both stay as they were, and nothing is created.
TEST_F(OutputsCli, AFifoOrASocketIsRefusedBeforeTheRun) {
  ASSERT_EQ(::mkfifo((work / "fifo").c_str(), 0644), 0);
  make_socket(work / "sock");
  const std::string bad = write_file(in / "bad.tri", "viewport 64 48\ntri 1 2 3\n");
  for (const auto& [name, kind] : {std::pair<std::string, std::string>{"fifo", "a FIFO"}, {"sock", "a socket"}}) {
    SCOPED_TRACE(name);
    const std::string path = (work / name).string();
    for (const std::string& flag : {std::string("--dump-triangles ") + w(name),
                                    "--engine rtl --wave-cycles 0:9 --wave " + w(name)}) {
      const Cmd r = run("render --triangles " + q(bad) + " --out " + w("out") + " " + flag);
      EXPECT_EQ(r.code, 1) << r.out;
      EXPECT_TRUE(contains(r.out, path + ": it is " + kind)) << r.out;
      EXPECT_FALSE(contains(r.out, "bad.tri")) << "refused before the input was read\n" << r.out;
    }
    Cmd r = run("bench --json " + w(name));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "--json " + path)) << r.out;
    EXPECT_FALSE(contains(r.out, "cyc/frag")) << "refused before the benchmark ran\n" << r.out;
    // A folder output named by a FIFO or socket.
    r = run("animate --scene flag --frames 1 --size 16x16 --out " + w(name));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "--out " + path)) << r.out;
    r = run("report cycles --scene fan --size 16x16 --no-wave --out " + w(name));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "--out " + path)) << r.out;
  }
  EXPECT_TRUE(S_ISFIFO(lstat_of(work / "fifo").st_mode));
  EXPECT_TRUE(S_ISSOCK(lstat_of(work / "sock").st_mode));
  EXPECT_EQ(names_in(work), (std::set<std::string>{"fifo", "sock"}));
}

// ---- The run's own inputs

// --dump-triangles naming the --triangles file, by its name, another
// spelling, a hard link or a symbolic link, is refused before the run, and
// the file is as it was; so is an --out folder holding it, even with
// --overwrite.
TEST_F(OutputsCli, AnOutputNeverReplacesTheTrianglesFile) {
  const fs::path tri = in / "in.tri";
  write_file(tri, kTriangles);
  fs::create_hard_link(tri, in / "hard.tri");
  fs::create_symlink(tri, work / "soft.tri");
  const std::string base = "render --triangles " + q(tri.string()) + " --quiet --out " + w("out");
  for (const std::string& dump : {tri.string(), (in / "." / "in.tri").string(), (in / "hard.tri").string(),
                                  (work / "soft.tri").string()}) {
    SCOPED_TRACE(dump);
    const Cmd r = run(base + " --dump-triangles " + q(dump));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "--dump-triangles " + dump + ": ")) << r.out;
    EXPECT_TRUE(contains(r.out, "the --triangles file this run reads")) << r.out;
  }
  Cmd r = run(base + " --engine rtl --wave-cycles 0:9 --wave " + q((in / "hard.tri").string()));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.out, "the --triangles file this run reads")) << r.out;
  EXPECT_EQ(read_file(tri), kTriangles);
  EXPECT_EQ(names_in(work), std::set<std::string>{"soft.tri"}) << "nothing ran";
  // The input inside the --out folder.
  r = run("render --triangles " + q(tri.string()) + " --quiet --overwrite --out " + q(in.string()));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.out, "--out " + in.string() + ": ")) << r.out;
  EXPECT_TRUE(contains(r.out, "the --triangles file this run reads")) << r.out;
  EXPECT_EQ(read_file(tri), kTriangles);
  EXPECT_EQ(names_in(in), (std::set<std::string>{"in.tri", "hard.tri"}));
}

// The files the input names: a triangle file's texture image, a scene file's
// texture image and OBJ mesh, and the scene file itself; in render, animate
// and report.
TEST_F(OutputsCli, AnOutputNeverReplacesWhatTheInputNames) {
  write_png(in / "tex.png");
  fs::copy_file(std::string(RS_HOST_TEST_DATA) + "/tetra.obj", in / "tetra.obj");
  const std::string tri = write_file(in / "tex.tri", "viewport 64 48\ntexture 0 file tex.png\ndraw tex=replace\n"
                                                      "tri -0.5 -0.5 0 1 0.5 -0.5 0 1 0 0.5 0 1 uv 0 0 1 0 0 1\n");
  const std::string scene = write_file(in / "s.json", R"({
  "camera": { "eye": [0, 0, 4], "fov": 40, "fp": 0.5, "bp": 10 },
  "textures": [ { "file": "tex.png" } ],
  "objects": [
    { "geometry": { "sphere": { "radius": 0.5 } }, "tessellation": [8, 4], "texture": { "index": 0 },
      "animation": { "spin_period": 2 } },
    { "geometry": { "mesh": { "file": "tetra.obj" } } }
  ]
})");
  const auto before = [&] {
    std::vector<std::string> c;
    for (const char* f : {"tex.png", "tetra.obj", "s.json", "tex.tri"}) c.push_back(read_file(in / f));
    return c;
  }();
  const std::string png = (in / "tex.png").string(), obj = (in / "tetra.obj").string();
  struct Case {
    std::string args, output, input;
  };
  const std::vector<Case> cases = {
      {"render --triangles " + q(tri) + " --dump-triangles " + q(png), "--dump-triangles " + png,
       "a texture image that " + tri + " names"},
      {"render --scene " + q(scene) + " --dump-triangles " + q(png), "--dump-triangles " + png, "a texture image that the scene file"},
      {"render --scene " + q(scene) + " --engine rtl --wave-cycles 0:9 --wave " + q(obj), "--wave " + obj,
       "a mesh that the scene file"},
      {"render --scene " + q(scene) + " --dump-triangles " + q(scene), "--dump-triangles " + scene,
       "the --scene file"},
      {"animate --scene " + q(scene) + " --frames 1 --size 16x16 --overwrite", "--out " + in.string(),
       "names); rastersim replaces the folder as a whole, so choose another folder (--overwrite does not"},
      {"report error-vs-runtime --scene " + q(scene) + " --size 16x16 --overwrite", "--out " + in.string(),
       "names); rastersim replaces the folder as a whole, so choose another folder (--overwrite does not"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const bool into_in = contains(c.args, "--overwrite");
    const Cmd r = run(c.args + " --out " + (into_in ? q(in.string()) : w("out")));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, c.output + ": ")) << r.out;
    EXPECT_TRUE(contains(r.out, c.input)) << r.out;
  }
  std::vector<std::string> after;
  for (const char* f : {"tex.png", "tetra.obj", "s.json", "tex.tri"}) after.push_back(read_file(in / f));
  EXPECT_EQ(after, before);
  EXPECT_EQ(names_in(in), (std::set<std::string>{"tex.png", "tetra.obj", "s.json", "tex.tri"}));
  EXPECT_EQ(names_in(work), std::set<std::string>{});
  // And the same run without the clash renders.
  const Cmd ok = run("render --triangles " + q(tri) + " --quiet --dump-triangles " + w("dump.tri") + " --out " + w("out"));
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_EQ(names_in(work), (std::set<std::string>{"dump.tri", "out"}));
}

// ---- Symbolic links

// A symbolic link is followed: the file it names is written, the link stays
// the same link; a dangling link's file is made; a link to an input is the
// input.
TEST_F(OutputsCli, ASymbolicLinkIsFollowed) {
  const std::string tri = write_file(in / "in.tri", kTriangles);
  write_file(work / "target.tri", "an older dump");
  fs::create_symlink("target.tri", work / "link.tri");
  fs::create_symlink("made.tri", work / "dangling.tri");
  const std::string base = "render --triangles " + q(tri) + " --quiet --out " + w("out");
  Cmd r = run(base + " --dump-triangles " + w("link.tri"));
  ASSERT_EQ(r.code, 0) << r.out;
  r = run(base + " --dump-triangles " + w("dangling.tri"));
  ASSERT_EQ(r.code, 0) << r.out;
  r = run(base + " --dump-triangles " + w("plain.tri"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::is_symlink(work / "link.tri"));
  EXPECT_EQ(fs::read_symlink(work / "link.tri"), "target.tri");
  EXPECT_TRUE(fs::is_symlink(work / "dangling.tri"));
  EXPECT_EQ(read_file(work / "target.tri"), read_file(work / "plain.tri"));
  EXPECT_EQ(read_file(work / "made.tri"), read_file(work / "plain.tri"));
  EXPECT_TRUE(contains(read_file(work / "plain.tri"), "viewport 64 48")) << read_file(work / "plain.tri");
  EXPECT_EQ(names_in(work),
            (std::set<std::string>{"link.tri", "target.tri", "dangling.tri", "made.tri", "plain.tri", "out"}));
  // A link to the input, and one into the --out folder (its file would go with the folder).
  fs::create_symlink(tri, work / "to_input.tri");
  r = run(base + " --dump-triangles " + w("to_input.tri"));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.out, "the --triangles file this run reads")) << r.out;
  fs::create_symlink("out/stats.json", work / "to_out.json");
  r = run(base + " --dump-triangles " + w("to_out.json"));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.out, "in the --out folder")) << r.out;
  EXPECT_EQ(read_file(tri), kTriangles);
  EXPECT_TRUE(fs::is_symlink(work / "to_input.tri"));
}

// ---- A second stop signal

// A long render (a Gray-Scott texture of many steps, made while the
// triangle file is read, then the draw) gets SIGTERM once its staging is
// made, again 1.5 s later and once more a second after that (so that one
// comes more than a whole second of the clock after the first): however it
// ends (the first honoured, or the later ones ending it at once), it ends by
// SIGTERM's code and leaves nothing, neither the hidden staging folder nor
// the staging file of --dump-triangles.
TEST_F(OutputsCli, ASecondSignalLeavesNoStaging) {
  const std::string tri = write_file(
      in / "slow.tri",
      "viewport 4096 4096\ntexture 0 gray_scott 9 0.055 0.062 1 0.5 1 8000 1 ff000000 ffffffff\n"
      "draw tex=modulate\ntri -1 -1 0 1 3 -1 0 1 -1 3 0 1 uv 0 0 2 0 0 2\n");
  const std::string script =
      "{ i=0; until ls -a " + q(work.string()) +
      " | grep -q '^\\.out\\.staging-'; do i=$((i+1)); [ $i -gt 600 ] && break; sleep 0.05; done; "
      "sleep 0.3; kill -TERM $$; sleep 1.5; kill -TERM $$; sleep 1; kill -TERM $$; } & exec env TMPDIR=" +
      q(tmp.string()) + " " + q(RASTERSIM_EXE) + " render --triangles " + q(tri) + " --out " + w("out") +
      " --dump-triangles " + w("dump.tri") + " 2>&1";
  const Cmd r = finish(::popen(("sh -c " + q(script) + " 2>&1").c_str(), "r"));
  EXPECT_EQ(r.code, 128 + SIGTERM) << r.out;
  EXPECT_EQ(names_in(work), std::set<std::string>{}) << r.out;
}

// ---- animate keeps render's promise

// animate's folder holds exactly the run's files: a shorter run after a
// longer one leaves no frame of the longer one, and stats.json lists the
// files; a folder holding another file is refused (and left as it was)
// unless --overwrite.
TEST_F(OutputsCli, AnimateReplacesItsFolderAsAWhole) {
  const std::string base = "animate --scene flag --size 32x24 --engine model --out " + w("out");
  Cmd r = run(base + " --frames 3");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(names_in(work / "out"),
            (std::set<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png", "animation.gif",
                                   "stats.json"}));
  r = run(base + " --frames 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::set<std::string> two = {"frame_0000.png", "frame_0001.png", "animation.gif", "stats.json"};
  EXPECT_EQ(names_in(work / "out"), two);
  const json st = read_json(work / "out" / "stats.json");
  EXPECT_EQ(st.at("files").get<std::set<std::string>>(), two);
  EXPECT_EQ(st.at("complete"), true);
  EXPECT_EQ(st.at("frame_stats").size(), 2u);
  EXPECT_EQ(names_in(work), std::set<std::string>{"out"}) << "no staging left beside it";

  write_file(work / "out" / "notes.txt", "mine");
  r = run(base + " --frames 1");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.out, "holds 'notes.txt'")) << r.out;
  std::set<std::string> with_notes = two;
  with_notes.insert("notes.txt");
  EXPECT_EQ(names_in(work / "out"), with_notes);
  r = run(base + " --frames 1 --overwrite");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(names_in(work / "out"), (std::set<std::string>{"frame_0000.png", "animation.gif", "stats.json"}));
  EXPECT_EQ(names_in(work), std::set<std::string>{"out"});
}

// A scene that does not move is refused naming every animated built-in; a
// scene file that animates gives the same frames as its built-in scene, and
// the period of its animations by default; one without a common period
// wants --dt.
TEST_F(OutputsCli, AnimateTakesSceneFilesThatMove) {
  Cmd r = run("animate --scene sphere --frames 2 --out " + w("still"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "not animated (animated scenes: snakes, flag")) << r.out;
  r = run("animate --scene " + q(std::string(RS_SCENES_DIR) + "/sphere.json") + " --frames 2 --out " + w("still"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "not animated")) << r.out;

  const std::string common = " --frames 2 --size 48x32 --engine both --out ";
  r = run("animate --scene flag" + common + w("builtin"));
  ASSERT_EQ(r.code, 0) << r.out;
  r = run("animate --scene " + q(std::string(RS_SCENES_DIR) + "/flag.json") + common + w("file"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "bit exact: yes")) << r.out;
  for (const char* f : {"frame_0000.png", "frame_0001.png"})
    EXPECT_EQ(read_file(work / "file" / f), read_file(work / "builtin" / f)) << f;
  EXPECT_NE(read_file(work / "file" / "frame_0000.png"), read_file(work / "file" / "frame_0001.png"))
      << "half a period apart, the flag has moved";
  const json st = read_json(work / "file" / "stats.json");
  EXPECT_EQ(st.at("period"), 2.0);
  EXPECT_EQ(st.at("dt"), 1.0);

  const std::string spins = write_file(in / "spins.json", R"({
  "objects": [
    { "geometry": { "sphere": { "radius": 0.5 } }, "animation": { "spin_period": 2 } },
    { "geometry": { "torus": { "R": 1, "r": 0.25 } }, "animation": { "spin_period": 3.14159265358979 } }
  ]
})");
  r = run("animate --scene " + q(spins) + " --frames 2 --size 16x16 --engine model --out " + w("spins"));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "give --dt")) << r.out;
  r = run("animate --scene " + q(spins) + " --frames 2 --dt 0.5 --size 16x16 --engine model --out " + w("spins"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(names_in(work), (std::set<std::string>{"builtin", "file", "spins"}));
}

// ---- bench and the help of bench and animate

// --scenes takes a comma list as the reports do, and words as before;
// --json naming a folder is refused before the benchmark runs.
TEST_F(OutputsCli, BenchTakesCommaListsAndChecksItsJsonFirst) {
  const std::string base = " --width 16 --height 16 --memory-size 0 --json ";
  for (const std::string& list : {std::string("fan,sphere:4x2"), std::string("fan sphere:4x2")}) {
    SCOPED_TRACE(list);
    const Cmd r = run("bench --scenes " + list + base + w("bench.json"));
    ASSERT_EQ(r.code, 0) << r.out;
    std::set<std::string> scenes;
    for (const json& e : read_json(work / "bench.json"))
      if (e.contains("scene")) scenes.insert(e.at("scene").get<std::string>());
    EXPECT_EQ(scenes, (std::set<std::string>{"fan", "sphere:4x2"}));
  }
  const Cmd r = run("bench --scenes fan --json " + q(work.string()));
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(contains(r.out, "--json " + work.string() + ": cannot write " + work.string() + ": Is a directory"))
      << r.out;
  EXPECT_FALSE(contains(r.out, "cyc/frag")) << "refused before the benchmark ran\n" << r.out;
  EXPECT_EQ(names_in(work), std::set<std::string>{"bench.json"});
}

TEST_F(OutputsCli, HelpOfBenchAndAnimateListsTheirOptions) {
  const Cmd b = run("bench --help");
  EXPECT_EQ(b.code, 0) << b.out;
  for (const char* o : {"--scenes", "--json", "--width", "--height"}) EXPECT_TRUE(contains(b.out, o)) << o << b.out;
  EXPECT_FALSE(contains(b.out, "cyc/frag")) << "help only, no benchmark";
  const Cmd a = run("animate --help");
  EXPECT_EQ(a.code, 0) << a.out;
  for (const char* o : {"--scene", "--frames", "--dt", "--size", "--engine", "--out", "--overwrite"})
    EXPECT_TRUE(contains(a.out, o)) << o << a.out;
  EXPECT_TRUE(contains(a.out, "snakes, flag")) << a.out;
  EXPECT_EQ(names_in(work), std::set<std::string>{});
}

}  // namespace
}  // namespace rs::test
