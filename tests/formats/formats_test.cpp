// Tests of rs_formats_gen and of the generated C++ layouts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "rs_formats.hpp"

namespace {

namespace fs = std::filesystem;

struct GenResult {
  int status;
  std::string err;
};

// Runs the generator on the given .def text in a scratch directory (with
// `files`, more files beside it, by name; `args` go before the paths); with
// `sv_out` and `hpp_out`, hands back what it wrote.
GenResult run_gen(const std::string& def_text, std::string* sv_out = nullptr, std::string* hpp_out = nullptr,
                  const std::vector<std::pair<std::string, std::string>>& files = {}, const std::string& args = "",
                  const std::string& def_path = "") {
  const fs::path dir = fs::temp_directory_path() / ("rs_formats_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path def = def_path.empty() ? dir / "in.def" : fs::path(def_path);
  const fs::path sv = dir / "out.sv", hpp = dir / "out.hpp", err = dir / "err.txt";
  if (def_path.empty()) std::ofstream(def) << def_text;
  for (const auto& [name, text] : files) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << text;
  }
  const std::string cmd = std::string(RS_FORMATS_GEN) + " " + args + " " + def.string() + " " + sv.string() + " " +
                          hpp.string() + " 2> " + err.string();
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

// The project's .def with each attribute set of rtl/attrs/, whichever the build chose.
TEST(FormatsGen, AcceptsTheProjectDefinitionsWithEveryAttributeSet) {
  const std::pair<const char*, int> sets[] = {{"default", 17}, {"wide", 18}};
  for (const auto& [name, rows] : sets) {
    std::string sv, hpp;
    GenResult r = run_gen("", &sv, &hpp, {}, std::string("-DATTRS=") + name, RS_FORMATS_DEF);
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_NE(sv.find("localparam int NUM_ATTRS = " + std::to_string(rows) + ";"), std::string::npos) << name;
    EXPECT_NE(hpp.find(std::string("(with rtl/attrs/") + name + ".def, rtl/tables/"), std::string::npos) << "the header names it";
  }
  // Without the variable, the include cannot be resolved.
  GenResult r = run_gen("", nullptr, nullptr, {}, "", RS_FORMATS_DEF);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("unknown variable 'ATTRS'"), std::string::npos) << r.err;
}

// include: a file's lines stand where the include does (at the top or inside
// a table), relative to the including file, with ${NAME} from -DNAME=VALUE;
// messages name the included file and its line.
TEST(FormatsGen, Include) {
  std::string sv, hpp;
  GenResult r = run_gen("const A 1\ninclude sub/${WHICH}.def\ntable T NUM_T\n  column v int\n  include rows.def\nend\n"
                        "const C B+NUM_T\n",
                        &sv, &hpp, {{"sub/two.def", "const B A+1  # from the file\n"}, {"rows.def", "row X 5\nrow Y 6\n"}},
                        "-DWHICH=two");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* want : {"B = 2;", "C = 4;", "T_Y = 1;"})
    EXPECT_NE(sv.find(std::string("localparam int ") + want), std::string::npos) << want << "\n" << sv;
  EXPECT_NE(sv.find("// from the file"), std::string::npos);
  EXPECT_NE(hpp.find("(with rtl/sub/two.def, rtl/rows.def)"), std::string::npos) << hpp.substr(0, 200);
  // Errors in an included file name that file and line.
  r = run_gen("const A 1\ninclude bad.def\n", nullptr, nullptr, {{"bad.def", "const B 2\nbogus\n"}});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("bad.def:2:"), std::string::npos) << r.err;
  expect_refused("include nowhere.def\n", "in.def:1:", "cannot open");
  expect_refused("include a b\n", "in.def:1:", "exactly one path");
  expect_refused("include ${NOPE}.def\n", "in.def:1:", "unknown variable 'NOPE'");
  r = run_gen("include self.def\n", nullptr, nullptr, {{"self.def", "include self.def\n"}});
  EXPECT_NE(r.err.find("includes itself"), std::string::npos) << r.err;
  r = run_gen("table T N\n  column v int\n  include rows.def\n", nullptr, nullptr, {{"rows.def", "row X 1\n"}});
  EXPECT_NE(r.err.find("in.def:1:"), std::string::npos) << "an unclosed block names where it opened: " << r.err;
}

// max(T_COL) and min(T_COL): the extremes of a table's int column.
TEST(FormatsGen, ColumnExtremes) {
  std::string sv, hpp;
  const GenResult r = run_gen(
      "enum k_e 1\n  value KA 0\nend\ntable T N\n  column bits int\n  column kind k_e\n"
      "  row X 7 KA\n  row Y 24 KA\n  row Z -3 KA\nend\nconst HI max(T_BITS)\nconst LO min(T_BITS)+1\n"
      "const M max(max(T_BITS),30)\n",
      &sv, &hpp);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* want : {"HI = 24;", "LO = -2;", "M = 30;"})
    EXPECT_NE(sv.find(std::string("localparam int ") + want), std::string::npos) << want << "\n" << sv;
  expect_refused("enum k_e 1\n  value KA 0\nend\ntable T N\n  column kind k_e\n  row X KA\nend\n"
                 "const A max(T_KIND)\n",
                 "in.def:8:", "not of integers");
  expect_refused("const A max(T_BITS)\n", "in.def:1:", "unknown name 'T_BITS'");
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

// reset= values: a struct with them (or with a field of such a struct) gets
// NAME_reset() and NAME_RESET in both languages, every other field 0.
TEST(FormatsGen, ResetValues) {
  std::string sv, hpp;
  const GenResult r = run_gen(
      "const N 3\nenum m_e 2\n  value MA 0\n  value MB 2\nend\n"
      "struct in_t\n  field mode m_e reset=MB\n  field k u:4\nend\n"
      "struct out_t\n  field a u:N reset=(1<<N)-1\n  field b s:5 reset=-3\n  field c u:2\n  field i in_t\nend\n"
      "struct plain_t\n  field z u:2\nend\n",
      &sv, &hpp);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* want : {"function automatic in_t in_reset();", "s.mode = MB;", "localparam in_t IN_RESET = in_reset();",
                           "s.a = 3'd7;", "s.b = -5'sd3;", "s.i = in_reset();", "localparam out_t OUT_RESET = out_reset();"})
    EXPECT_NE(sv.find(want), std::string::npos) << want << "\n" << sv;
  for (const char* want : {"constexpr in_t in_reset() {", "s_.mode = m_e::MB;", "s_.a = uint64_t(7u);",
                           "s_.b = int64_t(-3);", "s_.i = in_reset();", "inline constexpr out_t OUT_RESET = out_reset();"})
    EXPECT_NE(hpp.find(want), std::string::npos) << want << "\n" << hpp;
  EXPECT_EQ(sv.find("s.c ="), std::string::npos) << "a field without reset= is left at the '0 of the whole";
  EXPECT_EQ(sv.find("plain_reset"), std::string::npos) << "a struct without reset= values has no reset function";
  const std::string e = "enum m_e 2\n  value MA 0\n  value MB 2\nend\nstruct in_t\n  field k u:4\nend\n";
  expect_refused(e + "struct s_t\n  field a u:2 reset=4\nend\n", "in.def:9:", "does not fit");
  expect_refused(e + "struct s_t\n  field a s:3 reset=-5\nend\n", "in.def:9:", "does not fit");
  expect_refused(e + "struct s_t\n  field a m_e reset=1\nend\n", "in.def:9:", "not a value of m_e");
  expect_refused(e + "struct s_t\n  field a u:2 [2] reset=1\nend\n", "in.def:9:", "an array has no reset");
  expect_refused(e + "struct s_t\n  field a in_t reset=1\nend\n", "in.def:9:", "its own fields' reset=");
  expect_refused(e + "struct s_t\n  field a u:2 reset=\nend\n", "in.def:9:", "reset= needs a value");
  expect_refused(e + "struct s_t\n  field a u:2 reset=Q\nend\n", "in.def:9:", "unknown name 'Q'");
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

TEST(FormatsGen, RefusesMalformedTaps) {
  const std::string s = "struct a_t\n  field x u:3\nend\n";
  expect_refused(s + "tap one b_t p c\n", "in.def:4:", "not a struct or union");
  expect_refused(s + "tap one a_t p\n", "in.def:4:", "tap needs a name");
  expect_refused(s + "tap one a_t p c\ntap one a_t c d\n", "in.def:5:", "defined twice");
  expect_refused(s + "tap 9lives a_t p c\n", "in.def:4:", "bad tap name");
  expect_refused(s + "tap one a_t p c\ntap_unit q q_busy\n", "in.def:5:", "neither produces nor consumes");
  expect_refused(s + "tap one a_t p c\ntap_unit c c_busy\ntap_unit c c_busy\n", "in.def:6:", "defined twice");
  expect_refused(s + "tap one a_t p c clk_en\n", "in.def:4:", "must be src_en=SIGNAL");
  expect_refused(s + "tap one a_t p c src_en=9x\n", "in.def:4:", "must be src_en=SIGNAL");
  expect_refused(s + "link one\n", "in.def:4:", "link needs a name and a beat type");
  expect_refused(s + "link one b_t\n", "in.def:4:", "not a struct or union");
  expect_refused(s + "link one a_t\nlink one a_t\n", "in.def:5:", "defined twice");
  expect_refused(s + "tap one a_t p c\nlink one a_t\n", "in.def:5:", "is a tap already");
  expect_refused(s + "link one a_t en\n", "in.def:4:", "must be src_en=SIGNAL");
  // A beat made of registers behind a clock gate: the monitor takes the
  // gate's enable as a port (once) and its stream check compares after the
  // clocks it names; a tap without one compares after every clock.
  {
    const fs::path path = fs::temp_directory_path() / "rs_src_en_taps.sv";
    const GenResult g = run_gen(s + "tap one a_t p c src_en=p_en\ntap two a_t c d src_en=p_en\ntap three a_t d e\n",
                                nullptr, nullptr, {}, "--taps " + path.string());
    ASSERT_EQ(g.status, 0) << g.err;
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string sv = ss.str();
    fs::remove(path);
    const auto count = [&sv](const std::string& what) {
      size_t n = 0;
      for (size_t at = sv.find(what); at != std::string::npos; at = sv.find(what, at + 1)) ++n;
      return n;
    };
    EXPECT_EQ(count("input logic p_en"), 1u) << sv;
    EXPECT_EQ(count(".src_en_i(p_en)"), 2u) << sv;
    EXPECT_EQ(count(".src_en_i(1'b1)"), 1u) << sv;
  }
  // The C++ side of a good list: the X-macro and the arrays.
  std::string hpp;
  const GenResult r = run_gen(s + "tap one a_t p c  # p -> c\ntap_unit c c_busy\n", nullptr, &hpp);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(hpp.find("X(one, a_t, p, c)"), std::string::npos) << hpp;
  EXPECT_NE(hpp.find("{\"c\", \"c_busy\", 0, -1}"), std::string::npos) << hpp;
  // A monitor asked of a .def without taps.
  const GenResult none = run_gen(s, nullptr, nullptr, {}, "--taps " + (fs::temp_directory_path() / "rs_no_taps.sv").string());
  EXPECT_NE(none.status, 0);
  EXPECT_NE(none.err.find("has no tap lines"), std::string::npos) << none.err;
}

// The project's attribute table, as the units read it, in the build's
// configuration (RASTERSIM_ATTRS): what every unit relies on, and the rows the
// configuration promises.
TEST(Formats, AttributeTable) {
  using namespace rs::fmt;
  static_assert(ATTR_NAME.size() == NUM_ATTRS && ATTR_VTX_FRAC.size() == NUM_ATTRS && ATTR_COMP.size() == NUM_ATTRS);
  EXPECT_STREQ(ATTR_NAME[ATTR_Z], "Z");
  EXPECT_EQ(ATTR_GROUP[ATTR_Z], attr_group_e::AttrDepth);
  EXPECT_EQ(ATTR_OUT_BITS[ATTR_Z], DEPTH_BITS);
  EXPECT_EQ(ATTR_INTERP[ATTR_Z], attr_interp_e::InterpLinear) << "depth is interpolated linearly in screen space";
  EXPECT_EQ(ATTR_GROUP[ATTR_RHW], attr_group_e::AttrRhw);
  EXPECT_EQ(ATTR_SOURCE[ATTR_RHW], attr_source_e::SrcViewport);
  EXPECT_EQ(ATTR_INTERP[ATTR_RHW], attr_interp_e::InterpLinear);
  EXPECT_EQ(ATTR_VTX_FRAC[ATTR_RHW] + ATTR_OUT_BITS[ATTR_RHW], RHW_FRAC_BITS + 1) << "rhw <= 1.0 fits";
  EXPECT_EQ(RHW_FRAC_BITS, 23);
  EXPECT_LE(RHW_FRAC_BITS + 1, VTX_ATTR_BITS);
  for (size_t c = 0; c < 4; ++c) {
    const int64_t k = std::array<int64_t, 4>{ATTR_R, ATTR_G, ATTR_B, ATTR_A}[c];
    EXPECT_EQ(ATTR_GROUP[size_t(k)], attr_group_e::AttrColor);
    EXPECT_EQ(ATTR_COMP[size_t(k)], int64_t(c));
    EXPECT_EQ(ATTR_OUT_BITS[size_t(k)], COLOR_BITS);
  }
  int64_t widest = 0, least_frac = ATTR_FRAC_BITS;
  for (size_t k = 0; k < size_t(NUM_ATTRS); ++k) {
    SCOPED_TRACE(ATTR_NAME[k]);
    EXPECT_LE(ATTR_VTX_FRAC[k], ATTR_FRAC_BITS);
    EXPECT_LE(ATTR_OUT_BITS[k] + ATTR_VTX_FRAC[k], VTX_ATTR_BITS);
    const bool computed = ATTR_GROUP[k] == attr_group_e::AttrDepth || ATTR_GROUP[k] == attr_group_e::AttrRhw;
    EXPECT_EQ(ATTR_SOURCE[k] == attr_source_e::SrcViewport, computed) << "rs_viewport computes depth and 1/w";
    if (ATTR_INTERP[k] == attr_interp_e::InterpPersp) {
      EXPECT_EQ(ATTR_SOURCE[k], attr_source_e::SrcVertex);
    }
    for (size_t j = 0; j < k; ++j)
      EXPECT_FALSE(ATTR_GROUP[j] == ATTR_GROUP[k] && ATTR_COMP[j] == ATTR_COMP[k]) << "one row per component";
    widest = std::max(widest, ATTR_OUT_BITS[k]);
    least_frac = std::min(least_frac, ATTR_VTX_FRAC[k]);
  }
  EXPECT_EQ(FRAG_ATTR_BITS, widest) << "max(ATTR_OUT_BITS)";
  EXPECT_EQ(SETUP_PLANE_BITS, VTX_ATTR_BITS + ATTR_FRAC_BITS - least_frac) << "min(ATTR_VTX_FRAC)";
  // The texture coordinate rows: u + 16 in 5.19, the whole vertex value, perspective-correct.
  EXPECT_EQ(TEXCOORD_BITS, TEX_COORD_INT_BITS + TEX_COORD_FRAC_BITS);
  EXPECT_EQ(TEXCOORD_BITS, VTX_ATTR_BITS) << "5.19 fits the vertex value exactly";
  EXPECT_EQ(TEX_COORD_BIAS, 16 * (int64_t(1) << TEX_COORD_FRAC_BITS)) << "16.0";
  for (size_t k = 0; k < size_t(NUM_ATTRS); ++k) {
    if (ATTR_GROUP[k] != attr_group_e::AttrTexcoord) continue;
    EXPECT_EQ(ATTR_VTX_FRAC[k], 0) << ATTR_NAME[k];
    EXPECT_EQ(ATTR_OUT_BITS[k], TEXCOORD_BITS) << ATTR_NAME[k];
    EXPECT_EQ(ATTR_INTERP[k], attr_interp_e::InterpPersp) << ATTR_NAME[k];
  }
  // The configuration's rows, in its order.
  const std::string config = RS_ATTRS;
  std::vector<std::string> names(ATTR_NAME.begin(), ATTR_NAME.end());
  if (config == "default") {
    EXPECT_EQ(names, (std::vector<std::string>{"Z", "RHW", "R", "G", "B", "A", "U", "V", "NX", "NY", "NZ", "LX", "LY",
                                               "LZ", "VX", "VY", "VZ"}));
    int persp = 0;
    for (size_t k = 0; k < size_t(NUM_ATTRS); ++k) persp += ATTR_INTERP[k] == attr_interp_e::InterpPersp;
    EXPECT_EQ(persp, 11) << "U, V and the nine direction components";
  } else if (config == "wide") {
    EXPECT_EQ(names, (std::vector<std::string>{"U", "LZ", "R", "NX", "Z", "VX", "G", "LX", "V", "RHW", "VZ", "NY", "B",
                                               "AUX", "LY", "NZ", "A", "VY"}));
    int persp = 0;
    for (size_t k = 0; k < size_t(NUM_ATTRS); ++k) persp += ATTR_INTERP[k] == attr_interp_e::InterpPersp;
    EXPECT_EQ(persp, 11) << "U, V and the nine direction components";
    const size_t aux = size_t(std::find(names.begin(), names.end(), "AUX") - names.begin());
    EXPECT_EQ(ATTR_GROUP[aux], attr_group_e::AttrGeneric);
    EXPECT_EQ(ATTR_INTERP[aux], attr_interp_e::InterpLinear);
  } else {
    ADD_FAILURE() << "no expectations for attribute set " << config;
  }
  std::stringstream sv;
  sv << std::ifstream(RS_PKG_SV).rdbuf();
  std::string vtx = "localparam int ATTR_VTX_FRAC [NUM_ATTRS] = '{";
  for (int64_t k = 0; k < NUM_ATTRS; ++k) vtx += (k ? ", " : "") + std::to_string(ATTR_VTX_FRAC[size_t(k)]);
  EXPECT_NE(sv.str().find(vtx + "};"), std::string::npos) << "the package and the header say the same";
  EXPECT_NE(sv.str().find(std::string("rtl/attrs/") + config + ".def"), std::string::npos) << "the build's rows";
}

// Every width that the units take from the .def, against its formula's bound
// computed here from the base constants.
TEST(Formats, DerivedWidths) {
  using namespace rs::fmt;
  EXPECT_EQ(SUBPIX_HALF, int64_t(1) << (SUBPIX_BITS - 1));
  EXPECT_EQ((int64_t(5) * (1 << SUBPIX_BITS) - 1 + SUBPIX_CEIL_BIAS) >> SUBPIX_BITS, 5) << "ceil";
  EXPECT_EQ(int64_t(1) << (SCREEN_DELTA_BITS - 1), GUARD_BAND_PIXELS << SUBPIX_BITS);
  EXPECT_GE(CLIP_DIST_BITS - 1, CLIP_BITS - 1 + 2) << "|x + 2 w| < 3 2^39";
  EXPECT_EQ(CLIP_DIV_NUM_BITS, CLIP_DIST_BITS + CLIP_T_BITS);
  // rs_viewport: the Z dividend (z + w)(2^24 - 1) + w, and the rhw one w_min 2^24 + w.
  EXPECT_GE(VP_NUM_BITS - 1, CLIP_BITS + DEPTH_BITS);
  EXPECT_GE(VP_NUM_BITS - 1, CLIP_BITS - 1 + RHW_FRAC_BITS + 1 + 1);
  EXPECT_GE(VP_QUO_BITS, DEPTH_BITS);
  EXPECT_GE(VP_QUO_BITS, RHW_FRAC_BITS + 1);
  EXPECT_EQ(VP_PERSP_BITS, VTX_ATTR_BITS + RHW_FRAC_BITS + 1);
  // rs_setup: |numA| < 2^(plane bits + delta bits + 1), the gradient 2^SUBPIX_BITS times that.
  EXPECT_GE(SETUP_ATTR_QUO_BITS, SETUP_PLANE_BITS + SCREEN_DELTA_BITS + 1 + SUBPIX_BITS + 1);
  EXPECT_GE(SETUP_NUM_BITS, SETUP_ATTR_QUO_BITS + 2);
  EXPECT_GE(SETUP_WIDE_BITS, SETUP_ATTR_QUO_BITS + SCREEN_BITS + 3);
  // rs_setup_edges: |U0| < 2^(2 SCREEN_DELTA_BITS + 2), held in an edge_t's q; |A| = |dY| 2^SUBPIX_BITS.
  EXPECT_GE(SETUP_EDGE_NUM_BITS - 1, 2 * SCREEN_DELTA_BITS + 2);
  EXPECT_LE(SETUP_EDGE_NUM_BITS, EDGE_BITS);
  EXPECT_GE(SETUP_EDGE_DEN_BITS, SCREEN_DELTA_BITS + SUBPIX_BITS);
  EXPECT_LE(SETUP_EDGE_DEN_BITS, EDGE_COEF_BITS);
  // rs_setup_planes: numA signed, times the reciprocal, the model's __int128 holds it; c from the low bits.
  EXPECT_EQ(SETUP_GRAD_NUM_BITS, SETUP_PLANE_BITS + SCREEN_DELTA_BITS + 2);
  EXPECT_EQ(SETUP_GRAD_PROD_BITS, SETUP_GRAD_NUM_BITS + AREA_RECIP_BITS + 1);
  EXPECT_LE(SETUP_GRAD_PROD_BITS, 127);
  EXPECT_EQ(SETUP_GRAD_KEEP_BITS, ATTR_BITS + SUBPIX_BITS);
  EXPECT_EQ(AREA_RECIP_BITS, AREA_RECIP_ERR_BITS + 2);
  // The reciprocal's share of the gradient bound, below 2^-SETUP_RECIP_ERR_FRAC_BITS LSB for every
  // row (its value range 2^(VTX_ATTR_BITS - vtx_frac) LSB times 2^-AREA_RECIP_ERR_BITS), and
  // 3/16 + that below 1/2 LSB, so the written UNORM is within 1 LSB of the exact plane.
  for (size_t k = 0; k < size_t(NUM_ATTRS); ++k)
    EXPECT_GE(AREA_RECIP_ERR_BITS - (VTX_ATTR_BITS - ATTR_VTX_FRAC[k]), SETUP_RECIP_ERR_FRAC_BITS) << "row " << k;
  EXPECT_GE(SETUP_RECIP_ERR_FRAC_BITS, 3);
}

// The packed layout: the first field is the MSB, array element 0 at the LSB side.
TEST(Formats, LayoutFirstFieldIsMsb) {
  rs::fmt::frag_t f;
  f.tri_id = 0xDEADBEEF;
  uint32_t w[rs::fmt::frag_t::WORDS] = {};
  f.pack(w);
  // tri_id is the top 32 bits of the struct.
  EXPECT_EQ(rs::fmt::get_bits(w, rs::fmt::frag_t::WIDTH - 32, 32), 0xDEADBEEFu);
  rs::fmt::frag_t g;
  g.attr[0] = 0xAB;  // element 0 of the last field: bits 7..0
  uint32_t v[rs::fmt::frag_t::WORDS] = {};
  g.pack(v);
  EXPECT_EQ(v[0], 0xABu);
  EXPECT_EQ(rs::fmt::frag_t::WIDTH, 32 + 12 + 12 + rs::fmt::NUM_ATTRS * rs::fmt::FRAG_ATTR_BITS);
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
      {"frag_t", frag_t::WIDTH},           {"cfg_t", cfg_t::WIDTH},           {"draw_state_t", draw_state_t::WIDTH},
      {"clip_beat_t", clip_beat_t::WIDTH}, {"screen_beat_t", screen_beat_t::WIDTH},
      {"cull_beat_t", cull_beat_t::WIDTH}, {"setup_beat_t", setup_beat_t::WIDTH},
      {"span_beat_t", span_beat_t::WIDTH}, {"frag_beat_t", frag_beat_t::WIDTH},
      {"tex_coord_t", tex_coord_t::WIDTH}, {"tex_frag_t", tex_frag_t::WIDTH}, {"tex_state_t", tex_state_t::WIDTH},
      {"tex_desc_t", tex_desc_t::WIDTH},   {"tex_sampler_t", tex_sampler_t::WIDTH}, {"rgba8_t", rgba8_t::WIDTH},
      {"tex_req_t", tex_req_t::WIDTH},     {"interp_frag_t", interp_frag_t::WIDTH},
      {"interp_beat_t", interp_beat_t::WIDTH}, {"blend_state_t", blend_state_t::WIDTH},
      {"shade_vec_t", shade_vec_t::WIDTH}, {"shade_rgb_t", shade_rgb_t::WIDTH}, {"shade_state_t", shade_state_t::WIDTH},
      {"fault_t", fault_t::WIDTH}};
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
