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

// Runs the generator on the given .def text in a scratch directory; with
// `sv_out` and `hpp_out`, hands back what it wrote.
GenResult run_gen(const std::string& def_text, std::string* sv_out = nullptr, std::string* hpp_out = nullptr) {
  const fs::path dir = fs::temp_directory_path() / ("rs_formats_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path def = dir / "in.def", sv = dir / "out.sv", hpp = dir / "out.hpp", err = dir / "err.txt";
  std::ofstream(def) << def_text;
  const std::string cmd = std::string(RS_FORMATS_GEN) + " " + def.string() + " " + sv.string() + " " + hpp.string() +
                          " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  std::stringstream e, svt, hppt;
  e << std::ifstream(err).rdbuf();
  svt << std::ifstream(sv).rdbuf();
  hppt << std::ifstream(hpp).rdbuf();
  if (sv_out) *sv_out = svt.str();
  if (hpp_out) *hpp_out = hppt.str();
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

// Expressions: C precedence (shifts below sums below products), functions.
TEST(FormatsGen, ShiftsAndFunctions) {
  std::string sv, hpp;
  const GenResult r = run_gen(
      "const A 1<<4\nconst B clog2(17)\nconst C max(A,B)-min(3,2)\nconst D (A+B)>>1\nconst E 1<<2+1\n"
      "const F clog2(1)\nconst G clog2(16)\n",
      &sv, &hpp);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* want : {"A = 16;", "B = 5;", "C = 14;", "D = 10;", "E = 8;", "F = 0;", "G = 4;"}) {
    EXPECT_NE(sv.find(std::string("localparam int ") + want), std::string::npos) << want << "\n" << sv;
    EXPECT_NE(hpp.find(std::string("inline constexpr int64_t ") + want), std::string::npos) << want;
  }
  expect_refused("const A clog2(0)\n", "in.def:1:", "clog2 of 0");
  expect_refused("const A max(1)\n", "in.def:1:", "two arguments");
  expect_refused("const A 1<<63\n", "in.def:1:", "not in 0..62");
  expect_refused("const A 1<<(2\n", "in.def:1:", "missing ')'");
}

// A table: the count and row indices become constants, each column an array
// in both languages, in row order.
TEST(FormatsGen, TableGivesConstantsAndColumnArrays) {
  std::string sv, hpp;
  const GenResult r = run_gen(
      "const W 8\nenum k_e 2\n  value KA 0\n  value KB 2\nend\n"
      "table T NUM_T   # things\n  column kind k_e\n  column bits int\n"
      "  row X KB W*2   # the x\n  row Y KA 3\nend\n"
      "const AFTER NUM_T+T_Y\nstruct s_t\n  field v u:W [NUM_T]\nend\n",
      &sv, &hpp);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* want : {"NUM_T = 2;", "T_X = 0;", "T_Y = 1;", "AFTER = 3;"})
    EXPECT_NE(sv.find(std::string("localparam int ") + want), std::string::npos) << want << "\n" << sv;
  EXPECT_NE(sv.find("localparam k_e T_KIND [NUM_T] = '{KB, KA};"), std::string::npos) << sv;
  EXPECT_NE(sv.find("localparam int T_BITS [NUM_T] = '{16, 3};"), std::string::npos) << sv;
  EXPECT_NE(hpp.find("std::array<const char*, NUM_T> T_NAME = {\"X\", \"Y\"};"), std::string::npos) << hpp;
  EXPECT_NE(hpp.find("std::array<k_e, NUM_T> T_KIND = {k_e::KB, k_e::KA};"), std::string::npos) << hpp;
  EXPECT_NE(hpp.find("std::array<int64_t, NUM_T> T_BITS = {16, 3};"), std::string::npos) << hpp;
  EXPECT_NE(hpp.find("std::array<uint64_t, 2> v{}"), std::string::npos) << hpp;
}

TEST(FormatsGen, RefusesMalformedTables) {
  const std::string head = "enum k_e 1\n  value KA 0\nend\n";  // lines 1-3
  expect_refused(head + "table T N\n  column kind k_e\n  row X KA 1\nend\n", "in.def:6:", "needs a name and 1 values");
  expect_refused(head + "table T N\n  column kind k_e\n  row X 0\nend\n", "in.def:6:", "'0' is not a value of k_e");
  expect_refused(head + "table T N\n  column kind q_e\nend\n", "in.def:5:", "unknown column type");
  expect_refused(head + "table T N\n  column b int\n  row X 1\n  column c int\nend\n", "in.def:7:",
                 "columns come before the first row");
  expect_refused(head + "table T N\n  column b int\n  row X 1\n  row X 2\nend\n", "in.def:7:", "appears twice");
  expect_refused(head + "table T N\n  column b int\nend\n", "in.def:6:", "has no rows");
  expect_refused(head + "table t N\nend\n", "in.def:4:", "not an upper-case name");
  expect_refused(head + "table T N\n  column b int\n  row X 1\n", "in.def:4:", "never closed");
  expect_refused(head + "const T_X 1\ntable T N\n  column b int\n  row X 1\nend\n", "in.def:8:", "defined twice");
  expect_refused(head + "table T N\n  row X 1\nend\n", "in.def:5:", "columns before its rows");
}

// The project's attribute table, as the units read it.
TEST(FormatsGen, UnionGivesAccessorsInSystemVerilog) {
  std::string sv, hpp;
  const GenResult r = run_gen(
      "enum k_e 1\n  value KA 0\n  value KB 1\nend\n"
      "struct a_t\n  field x u:12\nend\n"
      "union u_t k_e  # a tagged union\n  member KA a a_t\n  member KB b s:5\nend\n",
      &sv, &hpp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(sv.find("k_e kind;"), std::string::npos) << sv;
  EXPECT_NE(sv.find("logic [11:0] body;"), std::string::npos) << sv;
  EXPECT_NE(sv.find("} u_t;  // 13 bits"), std::string::npos) << sv;
  EXPECT_NE(sv.find("function automatic a_t u_a(u_t u);"), std::string::npos) << sv;
  EXPECT_NE(sv.find("return $signed(u.body[4:0]);"), std::string::npos) << sv;
  EXPECT_NE(sv.find("function automatic u_t u_from_b(logic signed [4:0] v);"), std::string::npos) << sv;
  EXPECT_NE(hpp.find("static constexpr int BODY_WIDTH = 12;"), std::string::npos) << hpp;
  EXPECT_NE(hpp.find("static u_t from_b(const int64_t& v_)"), std::string::npos) << hpp;
}

TEST(FormatsGen, RefusesMalformedUnions) {
  const std::string e = "enum k_e 1\n  value KA 0\n  value KB 1\nend\nstruct a_t\n  field x u:3\nend\n";
  expect_refused(e + "union u_t nope_e\n  member KA a a_t\nend\n", "in.def:8:", "not an enum");
  expect_refused(e + "union u k_e\n  member KA a a_t\nend\n", "in.def:8:", "must end in _t");
  expect_refused(e + "union u_t k_e\n  member KC a a_t\nend\n", "in.def:9:", "not a value of k_e");
  expect_refused(e + "union u_t k_e\n  member KA a a_t\n  member KA b a_t\nend\n", "in.def:10:", "has a member already");
  expect_refused(e + "union u_t k_e\n  member KA a a_t\n  member KB a a_t\nend\n", "in.def:10:", "appears twice");
  expect_refused(e + "union u_t k_e\n  member KA kind a_t\nend\n", "in.def:9:", "kind or body");
  expect_refused(e + "union u_t k_e\n  member KA a a_t [2]\nend\n", "in.def:9:", "cannot be an array");
  expect_refused(e + "union u_t k_e\nend\n", "in.def:9:", "has no members");
  expect_refused(e + "union u_t k_e\n  field a a_t\nend\n", "in.def:9:", "inside union");
  expect_refused(e + "union u_t k_e\n  member KA a a_t\n", "in.def:8:", "never closed");
}

TEST(Formats, AttributeTable) {
  using namespace rs::fmt;
  static_assert(ATTR_NAME.size() == NUM_ATTRS && ATTR_VTX_FRAC.size() == NUM_ATTRS);
  EXPECT_STREQ(ATTR_NAME[ATTR_Z], "Z");
  EXPECT_EQ(ATTR_GROUP[ATTR_Z], attr_group_e::AttrDepth);
  EXPECT_EQ(ATTR_OUT_BITS[ATTR_Z], DEPTH_BITS);
  EXPECT_EQ(ATTR_INTERP[ATTR_Z], attr_interp_e::InterpLinear) << "depth is interpolated linearly in screen space";
  for (int64_t k = 0; k < NUM_ATTRS; ++k) {
    EXPECT_LE(ATTR_VTX_FRAC[size_t(k)], ATTR_FRAC_BITS) << ATTR_NAME[size_t(k)];
    EXPECT_LE(ATTR_OUT_BITS[size_t(k)] + ATTR_VTX_FRAC[size_t(k)], VTX_ATTR_BITS) << ATTR_NAME[size_t(k)];
  }
  std::stringstream sv;
  sv << std::ifstream(RS_PKG_SV).rdbuf();
  std::string vtx = "localparam int ATTR_VTX_FRAC [NUM_ATTRS] = '{";
  for (int64_t k = 0; k < NUM_ATTRS; ++k) vtx += (k ? ", " : "") + std::to_string(ATTR_VTX_FRAC[size_t(k)]);
  EXPECT_NE(sv.str().find(vtx + "};"), std::string::npos) << "the package and the header say the same";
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
