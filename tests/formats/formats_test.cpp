// Tests of rs_formats_gen and of the generated C++ layouts.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "rs_formats.hpp"

namespace {

namespace fs = std::filesystem;

struct GenResult {
  int status;
  std::string err;
};

// Runs the generator on the given .def text in a scratch directory.
GenResult run_gen(const std::string& def_text) {
  const fs::path dir = fs::temp_directory_path() / ("rs_formats_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path def = dir / "in.def", sv = dir / "out.sv", hpp = dir / "out.hpp", err = dir / "err.txt";
  std::ofstream(def) << def_text;
  const std::string cmd = std::string(RS_FORMATS_GEN) + " " + def.string() + " " + sv.string() + " " + hpp.string() +
                          " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  std::stringstream e;
  e << std::ifstream(err).rdbuf();
  fs::remove_all(dir);
  return {rc, e.str()};
}

void expect_refused(const std::string& text, const std::string& line_tag, const std::string& words) {
  GenResult r = run_gen(text);
  EXPECT_NE(r.status, 0) << text;
  EXPECT_NE(r.err.find(line_tag), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
}

TEST(FormatsGen, AcceptsTheProjectDefinitions) {
  std::stringstream def;
  def << std::ifstream(RS_FORMATS_DEF).rdbuf();
  GenResult r = run_gen(def.str());
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(FormatsGen, RefusesUnknownKeyword) { expect_refused("const A 1\nbogus B 2\n", "in.def:2:", "unknown keyword"); }
TEST(FormatsGen, RefusesUnknownName) { expect_refused("const A B+1\n", "in.def:1:", "unknown name 'B'"); }
TEST(FormatsGen, RefusesDuplicate) { expect_refused("const A 1\nconst A 2\n", "in.def:2:", "defined twice"); }
TEST(FormatsGen, RefusesUnknownFieldType) {
  expect_refused("struct s_t\n  field a q:3\nend\n", "in.def:2:", "unknown field type");
}
TEST(FormatsGen, RefusesTooWideField) {
  expect_refused("struct s_t\n  field a u:65\nend\n", "in.def:2:", "not in 1..64");
}
TEST(FormatsGen, RefusesReservedWord) {
  expect_refused("struct s_t\n  field edge u:3\nend\n", "in.def:2:", "reserved");
}
TEST(FormatsGen, RefusesUnclosedStruct) { expect_refused("struct s_t\n  field a u:3\n", "in.def:1:", "never closed"); }
TEST(FormatsGen, RefusesEnumValueTooWide) {
  expect_refused("enum e_e 2\n  value A 4\nend\n", "in.def:2:", "does not fit");
}
TEST(FormatsGen, RefusesTrailingGarbageInExpression) {
  expect_refused("const A 3 4\n", "in.def:1:", "unexpected");
}

// The packed layout: the first field is the MSB, array element 0 at the LSB side.
TEST(Formats, LayoutFirstFieldIsMsb) {
  rs::fmt::frag_t f;
  f.tri_id = 0xDEADBEEF;
  uint32_t w[rs::fmt::frag_t::WORDS] = {};
  f.pack(w);
  // tri_id is the top 32 bits of the 112-bit struct: bits 111..80.
  EXPECT_EQ(rs::fmt::get_bits(w, 80, 32), 0xDEADBEEFu);
  rs::fmt::frag_t g;
  g.rgba[0] = 0xAB;  // element 0 of the last field: bits 7..0
  uint32_t v[rs::fmt::frag_t::WORDS] = {};
  g.pack(v);
  EXPECT_EQ(v[0], 0xABu);
  EXPECT_EQ(rs::fmt::frag_t::WIDTH, 32 + 12 + 12 + 24 + 4 * 8);
}

TEST(Formats, PackUnpackRoundTrip) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) {
    rs::fmt::span_t s;
    s.tri_id = rng() & 0xFFFFFFFF;
    s.y = rng() & 0xFFF;
    s.x0 = rng() & 0xFFF;
    s.x1 = rng() & 0xFFF;
    for (auto& v : s.start) v = rs::fmt::sign_extend(rng(), rs::fmt::ATTR_BITS);
    for (auto& v : s.grad) v = rs::fmt::sign_extend(rng(), rs::fmt::ATTR_BITS);
    uint32_t w[rs::fmt::span_t::WORDS] = {};
    s.pack(w);
    EXPECT_EQ(rs::fmt::span_t::unpack(w), s);
  }
}

TEST(Formats, PackRefusesValuesThatDoNotFit) {
  rs::fmt::frag_t f;
  f.x = 4096;  // FB_DIM_BITS = 12
  uint32_t w[rs::fmt::frag_t::WORDS] = {};
  EXPECT_THROW(f.pack(w), std::logic_error);
  rs::fmt::span_t s;
  s.start[0] = int64_t(1) << 47;  // one past the largest ATTR_BITS value
  uint32_t v[rs::fmt::span_t::WORDS] = {};
  EXPECT_THROW(s.pack(v), std::logic_error);
}

TEST(Formats, SvPackageHasEveryStructWithItsWidth) {
  std::stringstream sv;
  sv << std::ifstream(RS_PKG_SV).rdbuf();
  const std::string t = sv.str();
  using namespace rs::fmt;
  const std::pair<const char*, int> structs[] = {
      {"clip_vtx_t", clip_vtx_t::WIDTH},   {"clip_tri_t", clip_tri_t::WIDTH}, {"screen_vtx_t", screen_vtx_t::WIDTH},
      {"screen_tri_t", screen_tri_t::WIDTH}, {"cull_tri_t", cull_tri_t::WIDTH}, {"edge_t", edge_t::WIDTH},
      {"plane_t", plane_t::WIDTH},         {"setup_tri_t", setup_tri_t::WIDTH}, {"span_t", span_t::WIDTH},
      {"frag_t", frag_t::WIDTH},           {"cfg_t", cfg_t::WIDTH}};
  for (const auto& [name, width] : structs)
    EXPECT_NE(t.find(std::string("} ") + name + ";  // " + std::to_string(width) + " bits"), std::string::npos)
        << name << " (" << width << " bits) is not in rs_pkg.sv with that width";
  // Every struct of the package is one of them.
  const std::regex typedef_end(R"(\} [a-z_0-9]+_t;  // [0-9]+ bits)");
  const auto n = std::distance(std::sregex_iterator(t.begin(), t.end(), typedef_end), std::sregex_iterator());
  EXPECT_EQ(size_t(n), std::size(structs));
  EXPECT_NE(t.find("localparam int ATTR_FRAC_BITS = " + std::to_string(rs::fmt::ATTR_FRAC_BITS) + ";"),
            std::string::npos);
}

}  // namespace
