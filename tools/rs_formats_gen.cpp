// rs_formats_gen: turns rtl/rs_formats.def, the single source of truth for the
// number formats and packed layouts that the RTL and the model share, into a
// SystemVerilog package and a C++ header. Any line it does not understand is
// an error (file:line: message, exit 1), so the two sides cannot drift apart.
//
// usage: rs_formats_gen [-DNAME=VALUE ...] [--taps OUT_TAPS.sv] [--busy OUT_BUSY.sv]
//                      [--stalls OUT_STALLS.sv] FORMATS.def OUT_PKG.sv OUT_HEADER.hpp
//   -DNAME=VALUE  sets the variable ${NAME} of include paths (the build's choice of
//                 attribute table: -DATTRS=default reads rtl/attrs/default.def)
//   --taps FILE   also writes rs_core_taps, the stream monitor of the tap lines
//   --busy FILE   also writes rs_core_busy, rs_core's busy term of the tap lines
//   --stalls FILE also writes rs_core_stalls, the stall injector of the tap lines

#include <cctype>
#include <algorithm>
#include <climits>
#include <iterator>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Const {
  std::string name;
  int64_t value;
  std::string comment;
};

struct EnumValue {
  std::string name;
  int64_t value;
  std::string comment;
};

struct Enum {
  std::string name;
  int width;
  std::vector<EnumValue> values;
};

enum class Kind { Signed, Unsigned, Enum, Struct };

struct Field {
  std::string name;
  Kind kind;
  int width;             // of one element
  std::string type_name; // enum or struct name
  int count;             // 0: scalar, else packed array of count elements
  std::string comment;
  int offset = 0;        // LSB position inside the struct
  // reset=EXPR: the field's value after reset (else 0); an enum field may name
  // one of its values. The struct's NAME_reset() and NAME_RESET give it.
  bool has_reset = false;
  int64_t reset_value = 0;
  std::string reset_word;  // as written
};

struct Struct {
  std::string name;
  std::vector<Field> fields;
  int width = 0;
  std::string comment;
  bool has_reset = false;  // a field, or a field's struct, has a reset= value
  // A tagged union: a field `kind` of enum tag_enum, then a body as wide as
  // the widest member, holding the member that kind names in its low bits.
  // fields are the members (all at offset 0), tags their kind values.
  bool is_union = false;
  std::string tag_enum;
  std::vector<int64_t> tags;
  std::vector<std::string> tag_words;
  int body_width = 0;
};

// A table: rows with a name and one value per column, each column an
// integer expression or a value of an enum. It defines COUNT (the number of
// rows) and PREFIX_ROW (each row's index) as constants, and each column as
// an array indexed by row (PREFIX_COLUMN in both languages), so that a unit
// loops over the rows and adding one is one line of the .def.
struct Column {
  std::string name;
  std::string enum_name;  // empty: an integer column
  std::string comment;
};

struct Row {
  std::string name;
  std::vector<int64_t> values;     // one per column
  std::vector<std::string> words;  // as written (an enum column's value name)
  std::string comment;
};

struct Table {
  std::string prefix;  // upper case, e.g. ATTR
  std::string count;   // e.g. NUM_ATTRS
  std::string comment;
  std::vector<Column> columns;
  std::vector<Row> rows;
};

// What the .def says, in the order it says it: constants, enums, structs
// and tables may refer to what comes before them.
struct Item {
  enum Kind { Const, Enum, Struct, Table } kind;
  size_t index;
};

// A stream boundary the harness taps (tap lines): the beat type that crosses
// it, the unit producing it and the one consuming it. rs_core names the
// stream's signals NAME_valid, NAME_ready and NAME_beat; the generated
// monitor (rs_core_taps, bound into rs_core) reports every beat through the
// DPI function rs_tap_NAME and counts the clocks a beat moved, waited and
// nothing was offered. A tap_unit line names a unit's busy signal in rs_core,
// for its busy and stalled clocks (stalled: busy while its output waits).
struct Tap {
  std::string name, type, producer, consumer, comment;
  std::string src_en;  // rs_core's signal given to its stream check's src_en_i; empty: 1'b1
};
// A link between two parts of rs_core that is no stream of the tap list (a
// unit's own input register, a draw gate's unit): rs_core names its signals
// NAME_valid, NAME_ready and NAME_beat, and rs_core_taps checks its valid/ready
// rule (u_check_NAME) without reporting its beats.
struct Link {
  std::string name, type, comment;
  std::string src_en;  // as Tap's
};
struct TapUnit {
  std::string name, busy, comment;
  int in = -1, out = -1;  // the taps it consumes and produces, -1 where none
};

struct Defs {
  std::vector<Tap> taps;
  std::vector<Link> links;
  std::vector<TapUnit> tap_units;
  std::vector<Const> consts;
  std::vector<Enum> enums;
  std::vector<Struct> structs;
  std::vector<Table> tables;
  std::vector<Item> order;
  std::map<std::string, int64_t> values;  // constants and enum values by name
  std::map<std::string, int> enum_index, struct_index;
  // Each finished table's columns by array name (PREFIX_COLUMN), for max(), min() over a column.
  std::map<std::string, std::pair<size_t, size_t>> column_index;  // table, column
  std::vector<std::string> included;  // the files read through include, as written there (expanded)
};

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Words reserved in SystemVerilog or C++: a name from the .def file must work in both.
bool is_reserved(const std::string& s) {
  static const char* const words[] = {
      "always", "and", "assign", "begin", "bit", "break", "buf", "byte", "case", "cell", "char",
      "class", "const", "continue", "default", "delete", "design", "do", "double", "edge", "else",
      "end", "enum", "event", "export", "extern", "final", "float", "for", "force", "function",
      "generate", "genvar", "if", "import", "initial", "inout", "input", "int", "integer",
      "interface", "local", "logic", "long", "longint", "module", "new", "not", "null", "or",
      "output", "package", "parameter", "priority", "property", "protected", "public", "real",
      "reg", "release", "return", "short", "shortint", "signed", "sizeof", "static", "string",
      "struct", "super", "switch", "table", "task", "this", "time", "type", "typedef", "union",
      "unique", "unsigned", "var", "virtual", "void", "wait", "while", "wire", "with", "xor",
      "tri", "tri0", "tri1", "triand", "trior", "trireg", "wand", "wor", "uwire", "supply0", "supply1",
      "bind", "assert", "assume", "cover", "sequence"};
  for (const char* w : words)
    if (s == w) return true;
  return false;
}

// Words reserved in C++ alone matter for a tap name (a sink method's name there).
bool is_cpp_keyword(const std::string& s) {
  static const char* const words[] = {
      "and", "auto", "bool", "break", "case", "catch", "char", "class", "const", "continue", "default",
      "delete", "do", "double", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
      "friend", "goto", "if", "inline", "int", "long", "namespace", "new", "not", "operator", "or",
      "private", "protected", "public", "return", "short", "signed", "sizeof", "static", "struct",
      "switch", "template", "this", "throw", "true", "try", "typedef", "union", "unsigned", "using",
      "virtual", "void", "volatile", "while", "xor"};
  for (const char* w : words)
    if (s == w) return true;
  return false;
}

bool is_word(const std::string& s);

bool is_ident(const std::string& s) {
  if (is_reserved(s)) return false;
  return is_word(s);
}

// Letters, digits and '_', not starting with a digit.
bool is_word(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Recursive-descent evaluation over integers and known names, with C's
// precedence: << >> below + - below * /; ( ); and the functions clog2(x)
// (the bits an index below x needs, as SystemVerilog's $clog2), max(a, b),
// min(a, b) and value_or(NAME, x) (NAME's value if defined, else x).
class Expr {
 public:
  Expr(const std::string& text, const Defs& defs) : s_(text), defs_(defs) {}
  int64_t eval() {
    int64_t v = shift();
    skip();
    if (pos_ != s_.size()) throw Error("unexpected '" + s_.substr(pos_) + "' in expression");
    return v;
  }

 private:
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool take(const char* op) {
    skip();
    const size_t n = std::char_traits<char>::length(op);
    if (s_.compare(pos_, n, op) != 0) return false;
    pos_ += n;
    return true;
  }
  int64_t shift() {
    int64_t v = sum();
    for (;;) {
      const bool left = take("<<");
      if (!left && !take(">>")) return v;
      const int64_t n = sum();
      if (n < 0 || n > 62) throw Error("shift by " + std::to_string(n) + " not in 0..62");
      if (left && (v > (INT64_MAX >> n) || v < (INT64_MIN >> n))) throw Error("shift overflows 64 bits");
      v = left ? v * (int64_t(1) << n) : v >> n;
    }
  }
  int64_t sum() {
    int64_t v = product();
    for (;;) {
      skip();
      if (pos_ < s_.size() && s_[pos_] == '+') { ++pos_; v += product(); }
      else if (pos_ < s_.size() && s_[pos_] == '-') { ++pos_; v -= product(); }
      else return v;
    }
  }
  int64_t product() {
    int64_t v = atom();
    for (;;) {
      skip();
      if (pos_ < s_.size() && s_[pos_] == '*') { ++pos_; v *= atom(); }
      else if (pos_ < s_.size() && s_[pos_] == '/') {
        ++pos_;
        int64_t d = atom();
        if (d == 0) throw Error("division by zero in expression");
        v /= d;
      } else return v;
    }
  }
  int64_t atom() {
    skip();
    if (pos_ >= s_.size()) throw Error("expression ends early");
    char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      int64_t v = shift();
      skip();
      if (pos_ >= s_.size() || s_[pos_] != ')') throw Error("missing ')' in expression");
      ++pos_;
      return v;
    }
    if (c == '-') { ++pos_; return -atom(); }
    if (std::isdigit(static_cast<unsigned char>(c))) {
      int64_t v = 0;
      while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_])))
        v = v * 10 + (s_[pos_++] - '0');
      return v;
    }
    size_t b = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
      ++pos_;
    std::string name = s_.substr(b, pos_ - b);
    if (name.empty()) throw Error(std::string("unexpected '") + c + "' in expression");
    if (name == "clog2" || name == "max" || name == "min") return call(name);
    if (name == "value_or") return value_or();
    auto it = defs_.values.find(name);
    if (it == defs_.values.end()) throw Error("unknown name '" + name + "' in expression");
    return it->second;
  }
  int64_t call(const std::string& f) {
    if (!take("(")) throw Error(f + " needs '(' after it");
    if (f != "clog2") {
      // max(PREFIX_COLUMN), min(PREFIX_COLUMN): the largest or least value of a table's int column.
      const size_t save = pos_;
      skip();
      const size_t b = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      const std::string name = s_.substr(b, pos_ - b);
      auto it = defs_.column_index.find(name);
      if (it != defs_.column_index.end() && take(")")) return aggregate(f, name, it->second);
      pos_ = save;
    }
    const int64_t a = shift();
    int64_t b = 0;
    if (f != "clog2") {
      if (!take(",")) throw Error(f + " takes two arguments");
      b = shift();
    }
    if (!take(")")) throw Error("missing ')' after the arguments of " + f);
    if (f == "max") return a > b ? a : b;
    if (f == "min") return a < b ? a : b;
    if (a < 1) throw Error("clog2 of " + std::to_string(a) + " (want 1 or more)");
    int64_t bits = 0;
    while ((int64_t(1) << bits) < a) ++bits;
    return bits;
  }
  // value_or(NAME, EXPR): the constant NAME if it is defined (a table row's index, say), else EXPR.
  int64_t value_or() {
    if (!take("(")) throw Error("value_or needs '(' after it");
    skip();
    const size_t b = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    const std::string name = s_.substr(b, pos_ - b);
    if (!is_word(name)) throw Error("value_or takes a name first");
    if (!take(",")) throw Error("value_or takes two arguments");
    const int64_t fallback = shift();
    if (!take(")")) throw Error("missing ')' after the arguments of value_or");
    auto it = defs_.values.find(name);
    return it == defs_.values.end() ? fallback : it->second;
  }
  int64_t aggregate(const std::string& f, const std::string& name, std::pair<size_t, size_t> at) const {
    const Table& t = defs_.tables[at.first];
    if (!t.columns[at.second].enum_name.empty())
      throw Error(f + "(" + name + "): " + name + " is a column of " + t.columns[at.second].enum_name +
                  " values, not of integers");
    int64_t v = t.rows[0].values[at.second];
    for (const Row& r : t.rows) v = f == "max" ? std::max(v, r.values[at.second]) : std::min(v, r.values[at.second]);
    return v;
  }
  std::string s_;
  const Defs& defs_;
  size_t pos_ = 0;
};

// Splits "a b c # comment" into words and the comment.
void split_line(const std::string& line, std::vector<std::string>& words, std::string& comment) {
  words.clear();
  comment.clear();
  std::string body = line;
  size_t hash = line.find('#');
  if (hash != std::string::npos) {
    comment = trim(line.substr(hash + 1));
    body = line.substr(0, hash);
  }
  std::istringstream in(body);
  std::string w;
  while (in >> w) words.push_back(w);
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string join_from(const std::vector<std::string>& w, size_t from) {
  std::string s;
  for (size_t i = from; i < w.size(); ++i) s += (i > from ? " " : "") + w[i];
  return s;
}

void define_name(Defs& d, const std::string& name, int64_t v) {
  if (!is_ident(name)) throw Error("'" + name + "' is not a valid name");
  if (d.values.count(name) || d.enum_index.count(name) || d.struct_index.count(name))
    throw Error("'" + name + "' is defined twice");
  d.values[name] = v;
}

Field parse_field(const std::vector<std::string>& w, const std::string& comment, const Defs& d) {
  // field NAME TYPE [COUNT] [reset=EXPR]   (TYPE and COUNT may contain spaces inside brackets)
  if (w.size() < 3) throw Error("a field needs a name and a type: field NAME TYPE [COUNT] [reset=EXPR]");
  Field f;
  f.name = w[1];
  f.comment = comment;
  if (!is_ident(f.name)) throw Error("'" + f.name + "' is not a valid field name (or is reserved in SystemVerilog or C++)");
  size_t type_end = w.size();
  if (w.back().rfind("reset=", 0) == 0) {
    f.has_reset = true;
    f.reset_word = w.back().substr(6);
    if (f.reset_word.empty()) throw Error("reset= needs a value: reset=EXPR");
    --type_end;
    if (type_end < 3) throw Error("a field needs a name and a type: field NAME TYPE [COUNT] [reset=EXPR]");
  }
  std::string rest = join_from(std::vector<std::string>(w.begin(), w.begin() + long(type_end)), 2);
  std::string type = rest, count;
  size_t br = rest.find('[');
  if (br != std::string::npos) {
    size_t close = rest.find(']', br);
    if (close == std::string::npos || trim(rest.substr(close + 1)) != "")
      throw Error("malformed array count in '" + rest + "'");
    type = trim(rest.substr(0, br));
    count = trim(rest.substr(br + 1, close - br - 1));
  }
  if (type.size() > 2 && (type[0] == 's' || type[0] == 'u') && type[1] == ':') {
    f.kind = type[0] == 's' ? Kind::Signed : Kind::Unsigned;
    int64_t wv = Expr(type.substr(2), d).eval();
    if (wv < 1 || wv > 64) throw Error("field width " + std::to_string(wv) + " not in 1..64");
    f.width = static_cast<int>(wv);
  } else if (d.enum_index.count(type)) {
    f.kind = Kind::Enum;
    f.type_name = type;
    f.width = d.enums[d.enum_index.at(type)].width;
  } else if (d.struct_index.count(type)) {
    f.kind = Kind::Struct;
    f.type_name = type;
    f.width = d.structs[d.struct_index.at(type)].width;
  } else {
    throw Error("unknown field type '" + type + "' (want s:WIDTH, u:WIDTH, an enum, a struct or a union)");
  }
  f.count = 0;
  if (!count.empty()) {
    int64_t c = Expr(count, d).eval();
    if (c < 1 || c > 64) throw Error("array count " + std::to_string(c) + " not in 1..64");
    f.count = static_cast<int>(c);
  }
  if (f.has_reset) {
    if (f.count) throw Error("field '" + f.name + "': an array has no reset= value (0 after reset)");
    if (f.kind == Kind::Struct)
      throw Error("field '" + f.name + "': a struct's reset value comes from its own fields' reset=");
    const int64_t v = Expr(f.reset_word, d).eval();
    const bool fits = f.kind == Kind::Signed
                          ? f.width == 64 || (v >= -(int64_t(1) << (f.width - 1)) && v < (int64_t(1) << (f.width - 1)))
                          : v >= 0 && (f.width == 64 || v < (int64_t(1) << f.width));
    if (!fits) throw Error("field '" + f.name + "': reset value " + std::to_string(v) + " does not fit");
    if (f.kind == Kind::Enum) {
      const Enum& e = d.enums[d.enum_index.at(f.type_name)];
      bool named = false;
      for (const EnumValue& ev : e.values) named = named || ev.value == v;
      if (!named) throw Error("field '" + f.name + "': reset value " + std::to_string(v) + " is not a value of " + e.name);
    }
    f.reset_value = v;
  }
  return f;
}

// The directory part of a path, with its slash ("" for a bare name).
std::string dir_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// An include path with every ${NAME} replaced by its -D value.
std::string expand(const std::string& text, const std::map<std::string, std::string>& vars) {
  std::string out;
  size_t i = 0;
  while (i < text.size()) {
    const size_t at = text.find("${", i);
    if (at == std::string::npos) {
      out += text.substr(i);
      break;
    }
    const size_t close = text.find('}', at);
    if (close == std::string::npos) throw Error("'${' without '}' in '" + text + "'");
    const std::string name = text.substr(at + 2, close - at - 2);
    auto it = vars.find(name);
    if (it == vars.end())
      throw Error("unknown variable '" + name + "' in '" + text + "' (give it with -D" + name + "=VALUE)");
    out += text.substr(i, at - i) + it->second;
    i = close + 1;
  }
  return out;
}

// `include PATH` reads PATH (relative to the file it stands in) as if its lines
// stood there, anywhere in the file: at the top level, or inside a table for
// its rows. Messages name the file and line they come from.
struct Source {
  std::string path;
  std::unique_ptr<std::ifstream> in;
  int lineno = 0;
};

Defs parse(const std::string& path, const std::map<std::string, std::string>& vars) {
  std::vector<Source> files;
  files.push_back({path, std::make_unique<std::ifstream>(path), 0});
  if (!*files.back().in) throw Error(path + ": cannot open");
  Defs d;
  std::string line;
  enum { Top, InEnum, InStruct, InUnion, InTable } state = Top;
  std::string open_at;  // file:line of the block being read
  std::vector<std::string> w;
  std::string comment;
  for (;;) {
    if (!std::getline(*files.back().in, line)) {
      files.pop_back();
      if (files.empty()) break;
      continue;
    }
    const int lineno = ++files.back().lineno;
    const std::string where = files.back().path + ":" + std::to_string(lineno);
    try {
      split_line(line, w, comment);
      if (w.empty()) continue;
      const std::string& kw = w[0];
      if (kw == "include") {
        if (w.size() != 2) throw Error("include needs exactly one path: include PATH");
        const std::string name = expand(w[1], vars);
        const std::string file = name[0] == '/' ? name : dir_of(files.back().path) + name;
        for (const Source& s : files)
          if (s.path == file) throw Error("'" + file + "' includes itself");
        auto in = std::make_unique<std::ifstream>(file);
        if (!*in) throw Error("cannot open '" + file + "' (include " + w[1] + ")");
        d.included.push_back(name);
        files.push_back({file, std::move(in), 0});
        continue;
      }
      if (state == Top) {
        if (kw == "const") {
          if (w.size() < 3) throw Error("const needs a name and a value");
          int64_t v = Expr(join_from(w, 2), d).eval();
          if (v < INT32_MIN || v > INT32_MAX) throw Error("constant " + w[1] + " does not fit 32 bits");
          define_name(d, w[1], v);
          d.order.push_back({Item::Const, d.consts.size()});
          d.consts.push_back({w[1], v, comment});
        } else if (kw == "enum") {
          if (w.size() != 3) throw Error("enum needs a name and a width: enum NAME WIDTH");
          if (!is_ident(w[1]) || d.values.count(w[1]) || d.enum_index.count(w[1]))
            throw Error("bad or duplicate enum name '" + w[1] + "'");
          int64_t wd = Expr(w[2], d).eval();
          if (wd < 1 || wd > 32) throw Error("enum width not in 1..32");
          d.enum_index[w[1]] = static_cast<int>(d.enums.size());
          d.order.push_back({Item::Enum, d.enums.size()});
          d.enums.push_back({w[1], static_cast<int>(wd), {}});
          state = InEnum;
          open_at = where;
        } else if (kw == "struct") {
          if (w.size() != 2) throw Error("struct needs exactly a name: struct NAME");
          if (!is_ident(w[1]) || d.struct_index.count(w[1]) || d.values.count(w[1]))
            throw Error("bad or duplicate struct name '" + w[1] + "'");
          d.struct_index[w[1]] = static_cast<int>(d.structs.size());
          d.order.push_back({Item::Struct, d.structs.size()});
          Struct st;
          st.name = w[1];
          st.comment = comment;
          d.structs.push_back(st);
          state = InStruct;
          open_at = where;
        } else if (kw == "union") {
          if (w.size() != 3) throw Error("union needs a name and its tag enum: union NAME ENUM");
          if (!is_ident(w[1]) || d.struct_index.count(w[1]) || d.values.count(w[1]) || d.enum_index.count(w[1]))
            throw Error("bad or duplicate union name '" + w[1] + "'");
          if (!d.enum_index.count(w[2])) throw Error("union tag '" + w[2] + "' is not an enum defined above");
          if (w[1].size() < 3 || w[1].substr(w[1].size() - 2) != "_t")
            throw Error("union name '" + w[1] + "' must end in _t (its accessors drop the _t)");
          d.struct_index[w[1]] = static_cast<int>(d.structs.size());
          d.order.push_back({Item::Struct, d.structs.size()});
          Struct u;
          u.name = w[1];
          u.comment = comment;
          u.is_union = true;
          u.tag_enum = w[2];
          d.structs.push_back(u);
          state = InUnion;
          open_at = where;
        } else if (kw == "table") {
          if (w.size() != 3) throw Error("table needs a prefix and a count name: table PREFIX COUNT");
          if (!is_ident(w[1]) || w[1] != upper(w[1])) throw Error("table prefix '" + w[1] + "' is not an upper-case name");
          for (const Table& t : d.tables)
            if (t.prefix == w[1]) throw Error("table " + w[1] + " is defined twice");
          if (!is_ident(w[2]) || d.values.count(w[2])) throw Error("bad or duplicate count name '" + w[2] + "'");
          d.tables.push_back({w[1], w[2], comment, {}, {}});
          state = InTable;
          open_at = where;
        } else if (kw == "tap") {
          if (w.size() != 5 && w.size() != 6)
            throw Error("tap needs a name, a beat type, a producer and a consumer: tap NAME TYPE FROM TO [src_en=SIGNAL]");
          // Every name made from it has a suffix or a prefix (NAME_valid, rs_tap_NAME), so even a
          // SystemVerilog keyword is a good tap name (input: the core's input).
          if (!is_word(w[1]) || is_cpp_keyword(w[1])) throw Error("bad tap name '" + w[1] + "'");
          for (const Tap& t : d.taps)
            if (t.name == w[1]) throw Error("tap '" + w[1] + "' is defined twice");
          if (!d.struct_index.count(w[2])) throw Error("tap type '" + w[2] + "' is not a struct or union defined above");
          if (!is_ident(w[3]) || !is_ident(w[4])) throw Error("tap producer and consumer must be unit names");
          std::string src_en;
          if (w.size() == 6) {
            const std::string key = "src_en=";
            if (w[5].rfind(key, 0) != 0 || !is_ident(w[5].substr(key.size())))
              throw Error("tap '" + w[1] + "': the word after the consumer must be src_en=SIGNAL, not '" + w[5] + "'");
            src_en = w[5].substr(key.size());
          }
          d.taps.push_back({w[1], w[2], w[3], w[4], comment, src_en});
        } else if (kw == "link") {
          if (w.size() != 3 && w.size() != 4)
            throw Error("link needs a name and a beat type: link NAME TYPE [src_en=SIGNAL]");
          if (!is_ident(w[1])) throw Error("bad link name '" + w[1] + "'");
          for (const Tap& t : d.taps)
            if (t.name == w[1]) throw Error("link '" + w[1] + "' is a tap already");
          for (const Link& l : d.links)
            if (l.name == w[1]) throw Error("link '" + w[1] + "' is defined twice");
          if (!d.struct_index.count(w[2])) throw Error("link type '" + w[2] + "' is not a struct or union defined above");
          std::string src_en;
          if (w.size() == 4) {
            const std::string key = "src_en=";
            if (w[3].rfind(key, 0) != 0 || !is_ident(w[3].substr(key.size())))
              throw Error("link '" + w[1] + "': the word after the type must be src_en=SIGNAL, not '" + w[3] + "'");
            src_en = w[3].substr(key.size());
          }
          d.links.push_back({w[1], w[2], comment, src_en});
        } else if (kw == "tap_unit") {
          if (w.size() != 3) throw Error("tap_unit needs a unit and its busy signal: tap_unit UNIT BUSY");
          if (!is_ident(w[1]) || !is_ident(w[2])) throw Error("bad tap_unit '" + join_from(w, 1) + "'");
          TapUnit u{w[1], w[2], comment};
          for (size_t i = 0; i < d.taps.size(); ++i) {
            if (d.taps[i].consumer == u.name) u.in = int(i);
            if (d.taps[i].producer == u.name) u.out = int(i);
          }
          if (u.in < 0 && u.out < 0) throw Error("tap_unit '" + u.name + "' neither produces nor consumes a tap above");
          for (const TapUnit& o : d.tap_units)
            if (o.name == u.name) throw Error("tap_unit '" + u.name + "' is defined twice");
          d.tap_units.push_back(u);
        } else {
          throw Error("unknown keyword '" + kw + "' (want const, enum, struct, union, table, tap, link, tap_unit or include)");
        }
      } else if (state == InTable) {
        Table& t = d.tables.back();
        if (kw == "end") {
          if (w.size() != 1) throw Error("'end' takes nothing after it");
          if (t.rows.empty()) throw Error("table " + t.prefix + " has no rows");
          // The count and the row indices are constants, usable from here on.
          define_name(d, t.count, int64_t(t.rows.size()));
          d.order.push_back({Item::Const, d.consts.size()});
          d.consts.push_back({t.count, int64_t(t.rows.size()), "rows of table " + t.prefix});
          for (size_t r = 0; r < t.rows.size(); ++r) {
            const std::string n = t.prefix + "_" + t.rows[r].name;
            define_name(d, n, int64_t(r));
            d.order.push_back({Item::Const, d.consts.size()});
            d.consts.push_back({n, int64_t(r), t.rows[r].comment});
          }
          for (size_t c = 0; c < t.columns.size(); ++c)
            d.column_index[t.prefix + "_" + t.columns[c].name] = {d.tables.size() - 1, c};
          d.order.push_back({Item::Table, d.tables.size() - 1});
          state = Top;
        } else if (kw == "column") {
          if (!t.rows.empty()) throw Error("columns come before the first row");
          if (w.size() != 3) throw Error("column needs a name and a type: column NAME int|ENUM");
          const std::string n = upper(w[1]);
          if (!is_ident(w[1]) || n == "NAME") throw Error("'" + w[1] + "' is not a valid column name");
          for (const Column& c : t.columns)
            if (c.name == n) throw Error("column '" + w[1] + "' appears twice");
          if (w[2] != "int" && !d.enum_index.count(w[2]))
            throw Error("unknown column type '" + w[2] + "' (want int or an enum defined above)");
          t.columns.push_back({n, w[2] == "int" ? "" : w[2], comment});
        } else if (kw == "row") {
          if (t.columns.empty()) throw Error("a table needs its columns before its rows");
          if (w.size() != t.columns.size() + 2)
            throw Error("row needs a name and " + std::to_string(t.columns.size()) + " values (one word each), got " +
                        std::to_string(w.size() < 2 ? 0 : w.size() - 2));
          if (!is_ident(w[1])) throw Error("'" + w[1] + "' is not a valid row name");
          for (const Row& r : t.rows)
            if (r.name == w[1]) throw Error("row '" + w[1] + "' appears twice");
          Row r{w[1], {}, {}, comment};
          for (size_t c = 0; c < t.columns.size(); ++c) {
            const Column& col = t.columns[c];
            const int64_t v = Expr(w[2 + c], d).eval();
            if (!col.enum_name.empty()) {
              const Enum& e = d.enums[d.enum_index.at(col.enum_name)];
              bool found = false;
              for (const EnumValue& ev : e.values) found = found || ev.name == w[2 + c];
              if (!found) throw Error("'" + w[2 + c] + "' is not a value of " + col.enum_name);
            } else if (v < INT32_MIN || v > INT32_MAX) {
              throw Error("value " + std::to_string(v) + " of column " + col.name + " does not fit 32 bits");
            }
            r.values.push_back(v);
            r.words.push_back(w[2 + c]);
          }
          t.rows.push_back(r);
        } else {
          throw Error("unknown keyword '" + kw + "' inside table (want column, row or end)");
        }
      } else if (state == InUnion) {
        Struct& u = d.structs.back();
        const Enum& tag = d.enums[d.enum_index.at(u.tag_enum)];
        if (kw == "end") {
          if (w.size() != 1) throw Error("'end' takes nothing after it");
          if (u.fields.empty()) throw Error("union " + u.name + " has no members");
          for (const Field& f : u.fields) u.body_width = std::max(u.body_width, f.width);
          u.width = tag.width + u.body_width;
          state = Top;
        } else if (kw == "member") {
          // member TAG NAME TYPE
          if (w.size() < 4) throw Error("a member needs a tag value, a name and a type: member TAG NAME TYPE");
          bool found = false;
          for (const EnumValue& ev : tag.values) found = found || ev.name == w[1];
          if (!found) throw Error("'" + w[1] + "' is not a value of " + u.tag_enum);
          for (const std::string& t : u.tag_words)
            if (t == w[1]) throw Error("tag " + w[1] + " has a member already");
          std::vector<std::string> fw(w.begin() + 1, w.end());
          fw[0] = "field";
          Field f = parse_field(fw, comment, d);
          if (f.name == "kind" || f.name == "body") throw Error("a member cannot be named kind or body");
          if (f.count) throw Error("a member cannot be an array; wrap it in a struct");
          if (f.has_reset) throw Error("a member has no reset= value (a union is 0 after reset)");
          for (const Field& o : u.fields)
            if (o.name == f.name) throw Error("member '" + f.name + "' appears twice");
          u.fields.push_back(f);
          u.tags.push_back(d.values.at(w[1]));
          u.tag_words.push_back(w[1]);
        } else {
          throw Error("unknown keyword '" + kw + "' inside union (want member or end)");
        }
      } else if (state == InEnum) {
        Enum& e = d.enums.back();
        if (kw == "end") {
          if (w.size() != 1) throw Error("'end' takes nothing after it");
          if (e.values.empty()) throw Error("enum " + e.name + " has no values");
          state = Top;
        } else if (kw == "value") {
          if (w.size() < 3) throw Error("value needs a name and a number");
          int64_t v = Expr(join_from(w, 2), d).eval();
          if (v < 0 || v >= (int64_t(1) << e.width))
            throw Error("value " + std::to_string(v) + " does not fit " + std::to_string(e.width) + " bits");
          define_name(d, w[1], v);
          e.values.push_back({w[1], v, comment});
        } else {
          throw Error("unknown keyword '" + kw + "' inside enum (want value or end)");
        }
      } else {
        Struct& s = d.structs.back();
        if (kw == "end") {
          if (w.size() != 1) throw Error("'end' takes nothing after it");
          if (s.fields.empty()) throw Error("struct " + s.name + " has no fields");
          int off = 0;
          for (auto it = s.fields.rbegin(); it != s.fields.rend(); ++it) {
            it->offset = off;
            off += it->width * (it->count ? it->count : 1);
          }
          s.width = off;
          for (const Field& f : s.fields)
            s.has_reset = s.has_reset || f.has_reset ||
                          (f.kind == Kind::Struct && d.structs[d.struct_index.at(f.type_name)].has_reset);
          state = Top;
        } else if (kw == "field") {
          Field f = parse_field(w, comment, d);
          for (const Field& o : s.fields)
            if (o.name == f.name) throw Error("field '" + f.name + "' appears twice");
          s.fields.push_back(f);
        } else {
          throw Error("unknown keyword '" + kw + "' inside struct (want field or end)");
        }
      }
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
  }
  if (state != Top) throw Error(open_at + ": enum, struct, union or table is never closed with 'end'");
  return d;
}

std::string comment_suffix(const std::string& c) { return c.empty() ? "" : "  // " + c; }

std::string sv_range(int width) { return "[" + std::to_string(width - 1) + ":0]"; }

std::string sv_type(const Field& f) {
  std::string arr = f.count ? sv_range(f.count) : "";
  if (f.kind == Kind::Signed) return "logic signed " + arr + sv_range(f.width);
  if (f.kind == Kind::Unsigned) return "logic " + arr + sv_range(f.width);
  return f.type_name + (f.count ? " " + arr : "");
}

// A struct's reset function and constant: draw_state_t -> draw_state_reset(), DRAW_STATE_RESET.
std::string reset_base(const std::string& name) {
  return name.size() > 2 && name.compare(name.size() - 2, 2, "_t") == 0 ? name.substr(0, name.size() - 2) : name;
}
std::string reset_fn(const std::string& name) { return reset_base(name) + "_reset"; }
std::string reset_const(const std::string& name) { return upper(reset_base(name)) + "_RESET"; }

// The name of an enum field's value v (parse_field checked there is one).
std::string enum_value_name(const Defs& d, const Field& f, int64_t v) {
  for (const EnumValue& ev : d.enums[d.enum_index.at(f.type_name)].values)
    if (ev.value == v) return ev.name;
  throw Error("no value " + std::to_string(v) + " in " + f.type_name);
}

// The fields a struct's reset sets: those with reset=, and those of a struct type with one.
bool resets_field(const Defs& d, const Field& f) {
  return f.has_reset || (f.kind == Kind::Struct && d.structs[d.struct_index.at(f.type_name)].has_reset);
}

// The reset function and constant of a struct with reset= fields: every other bit 0.
void write_sv_reset(const Defs& d, const Struct& s, std::ostream& o) {
  o << "  // " << s.name << " after reset: the fields' reset= values in rs_formats.def, every other bit 0.\n";
  o << "  function automatic " << s.name << " " << reset_fn(s.name) << "();\n";
  o << "    " << s.name << " s;\n";
  o << "    s = '0;\n";
  for (const Field& f : s.fields) {
    if (!resets_field(d, f)) continue;
    o << "    s." << f.name << " = ";
    if (f.kind == Kind::Struct) o << reset_fn(f.type_name) << "()";
    else if (f.kind == Kind::Enum) o << enum_value_name(d, f, f.reset_value);
    else if (f.reset_value < 0) o << "-" << f.width << "'sd" << -f.reset_value;
    else o << f.width << "'" << (f.kind == Kind::Signed ? "sd" : "d") << f.reset_value;
    o << ";\n";
  }
  o << "    return s;\n";
  o << "  endfunction\n";
  o << "  localparam " << s.name << " " << reset_const(s.name) << " = " << reset_fn(s.name) << "();\n\n";
}

// The name of a union without its _t: the prefix of its accessors.
std::string union_base(const Struct& u) { return u.name.substr(0, u.name.size() - 2); }

// A tagged union as a packed struct of its tag and its body, with a reader
// and a constructor function per member.
void write_sv_union(const Struct& u, std::ostream& o) {
  o << "  typedef struct packed {" << comment_suffix(u.comment) << "\n";
  o << "    " << u.tag_enum << " kind;  // which member the body holds\n";
  o << "    logic " << sv_range(u.body_width) << " body;  // that member, in its low bits; the rest zero\n";
  o << "  } " << u.name << ";  // " << u.width << " bits\n";
  const std::string base = union_base(u);
  for (size_t m = 0; m < u.fields.size(); ++m) {
    const Field& f = u.fields[m];
    const std::string t = sv_type(f);
    o << "  // " << u.tag_words[m] << ": " << f.name << (f.comment.empty() ? "" : ", " + f.comment) << "\n";
    o << "  // verilator lint_off UNUSEDSIGNAL\n";  // the tag and the body above the member are not read
    o << "  function automatic " << t << " " << base << "_" << f.name << "(" << u.name << " u);\n";
    o << "    return " << (f.kind == Kind::Signed ? "$signed(" : "") << "u.body" << sv_range(f.width)
      << (f.kind == Kind::Signed ? ")" : "") << ";\n";
    o << "  endfunction\n";
    o << "  // verilator lint_on UNUSEDSIGNAL\n";
    o << "  function automatic " << u.name << " " << base << "_from_" << f.name << "(" << t << " v);\n";
    o << "    " << u.name << " u;\n";
    o << "    u.kind = " << u.tag_words[m] << ";\n";
    // A member as wide as the body fills it: no zeroing first (the simulator would write the body twice).
    if (f.width < u.body_width) {
      o << "    u.body = '0;\n";
      o << "    u.body" << sv_range(f.width) << " = v;\n";
    } else {
      o << "    u.body = v;\n";
    }
    o << "    return u;\n";
    o << "  endfunction\n";
  }
  o << "\n";
}

void write_sv(const Defs& d, const std::string& src, std::ostream& o) {
  o << "// Generated from " << src << " by rs_formats_gen. Do not edit: change the .def file.\n";
  o << "// verilator lint_off UNUSEDPARAM\n";
  o << "package rs_pkg;\n\n";
  for (const Const& c : d.consts)
    o << "  localparam int " << c.name << " = " << c.value << ";" << comment_suffix(c.comment) << "\n";
  o << "\n";
  for (const Enum& e : d.enums) {
    o << "  typedef enum logic " << sv_range(e.width) << " {\n";
    for (size_t i = 0; i < e.values.size(); ++i) {
      const EnumValue& v = e.values[i];
      o << "    " << v.name << " = " << e.width << "'d" << v.value << (i + 1 < e.values.size() ? "," : "")
        << comment_suffix(v.comment) << "\n";
    }
    o << "  } " << e.name << ";\n\n";
  }
  for (const Table& t : d.tables) {
    o << "  // Table " << t.prefix << ": " << t.comment << "\n";
    o << "  // rows:";
    for (const Row& r : t.rows) o << " " << t.prefix << "_" << r.name;
    o << "\n";
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const Column& col = t.columns[c];
      o << "  localparam " << (col.enum_name.empty() ? "int" : col.enum_name) << " " << t.prefix << "_" << col.name
        << " [" << t.count << "] = '{";
      for (size_t r = 0; r < t.rows.size(); ++r)
        o << (r ? ", " : "") << (col.enum_name.empty() ? std::to_string(t.rows[r].values[c]) : t.rows[r].words[c]);
      o << "};" << comment_suffix(col.comment) << "\n";
    }
    o << "\n";
  }
  for (const Struct& s : d.structs) {
    if (s.is_union) {
      write_sv_union(s, o);
      continue;
    }
    o << "  typedef struct packed {" << comment_suffix(s.comment) << "\n";
    for (const Field& f : s.fields) o << "    " << sv_type(f) << " " << f.name << ";" << comment_suffix(f.comment) << "\n";
    o << "  } " << s.name << ";  // " << s.width << " bits\n\n";
    if (s.has_reset) write_sv_reset(d, s, o);
  }
  if (!d.taps.empty())
    o << "  localparam int NUM_TAPS = " << d.taps.size() << ";  // the tap lines: rs_core's tap_stall_i, a bit each\n\n";
  o << "endpackage\n";
  o << "// verilator lint_on UNUSEDPARAM\n";
}

std::string cpp_type(const Field& f) {
  std::string t = f.kind == Kind::Signed ? "int64_t" : f.kind == Kind::Unsigned ? "uint64_t" : f.type_name;
  return f.count ? "std::array<" + t + ", " + std::to_string(f.count) + ">" : t;
}

// One element of a field: `ref` written at bit offset `off` (an expression added to off_).
void emit_pack(const Field& f, const std::string& ref, const std::string& off, const std::string& where,
               std::ostream& o) {
  if (f.kind == Kind::Struct) {
    o << "    " << ref << ".pack(w_, off_ + " << off << ");\n";
  } else if (f.kind == Kind::Enum) {
    o << "    put_bits(w_, off_ + " << off << ", " << f.width << ", fit_unsigned(uint64_t(" << ref << "), "
      << f.width << ", \"" << where << "\"));\n";
  } else if (f.kind == Kind::Signed) {
    o << "    put_bits(w_, off_ + " << off << ", " << f.width << ", fit_signed(" << ref << ", " << f.width
      << ", \"" << where << "\"));\n";
  } else {
    o << "    put_bits(w_, off_ + " << off << ", " << f.width << ", fit_unsigned(" << ref << ", " << f.width
      << ", \"" << where << "\"));\n";
  }
}

void emit_unpack(const Field& f, const std::string& ref, const std::string& off, std::ostream& o) {
  if (f.kind == Kind::Struct)
    o << "    " << ref << " = " << f.type_name << "::unpack(w_, off_ + " << off << ");\n";
  else if (f.kind == Kind::Enum)
    o << "    " << ref << " = " << f.type_name << "(get_bits(w_, off_ + " << off << ", " << f.width << "));\n";
  else if (f.kind == Kind::Signed)
    o << "    " << ref << " = sign_extend(get_bits(w_, off_ + " << off << ", " << f.width << "), " << f.width << ");\n";
  else
    o << "    " << ref << " = get_bits(w_, off_ + " << off << ", " << f.width << ");\n";
}

std::string describe_expr(const Field& f, const std::string& ref) {
  if (f.kind == Kind::Struct) return ref + ".describe()";
  if (f.kind == Kind::Enum) return "std::string(to_string(" + ref + "))";
  return "std::to_string(" + ref + ")";
}

// A tagged union: its kind and one member per tag value, of which only the
// one kind names is meaningful (packed, compared and described).
void write_cpp_union(const Struct& u, std::ostream& o) {
  const int tw = u.width - u.body_width;
  o << "struct " << u.name << " {" << comment_suffix(u.comment) << "\n";
  o << "  static constexpr int WIDTH = " << u.width << ";\n";
  o << "  static constexpr int WORDS = " << (u.width + 31) / 32 << ";\n";
  o << "  static constexpr int BODY_WIDTH = " << u.body_width << ";\n";
  o << "  " << u.tag_enum << " kind{};  // which member is meant\n";
  for (const Field& f : u.fields) o << "  " << cpp_type(f) << " " << f.name << "{};" << comment_suffix(f.comment) << "\n";
  o << "\n  // Makes a beat holding one member.\n";
  for (size_t m = 0; m < u.fields.size(); ++m) {
    const Field& f = u.fields[m];
    o << "  static " << u.name << " from_" << f.name << "(const " << cpp_type(f) << "& v_) {\n    " << u.name
      << " u_;\n    u_.kind = " << u.tag_enum << "::" << u.tag_words[m] << ";\n    u_." << f.name
      << " = v_;\n    return u_;\n  }\n";
  }
  o << "  bool operator==(const " << u.name << "& o_) const {\n    if (kind != o_.kind) return false;\n"
    << "    switch (kind) {\n";
  for (size_t m = 0; m < u.fields.size(); ++m)
    o << "      case " << u.tag_enum << "::" << u.tag_words[m] << ": return " << u.fields[m].name << " == o_."
      << u.fields[m].name << ";\n";
  o << "      default: return true;\n    }\n  }\n";
  o << "  // Writes the union at bit offset off of w: kind above the body, the body zero but for its member.\n";
  o << "  void pack(uint32_t* w_, int off_ = 0) const {\n";
  o << "    put_bits(w_, off_ + " << u.body_width << ", " << tw << ", fit_unsigned(uint64_t(kind), " << tw << ", \""
    << u.name << ".kind\"));\n";
  o << "    for (int i_ = 0; i_ < " << u.body_width << "; i_ += 64) put_bits(w_, off_ + i_, " << u.body_width
    << " - i_ < 64 ? " << u.body_width << " - i_ : 64, 0);\n";
  o << "    switch (kind) {\n";
  for (size_t m = 0; m < u.fields.size(); ++m) {
    o << "      case " << u.tag_enum << "::" << u.tag_words[m] << ": {\n";
    emit_pack(u.fields[m], u.fields[m].name, "0", u.name + "." + u.fields[m].name, o);
    o << "        break;\n      }\n";
  }
  o << "      default: break;\n    }\n  }\n";
  o << "  // Reads the union from bit offset off of w.\n";
  o << "  static " << u.name << " unpack(const uint32_t* w_, int off_ = 0) {\n    " << u.name << " s_;\n";
  o << "    s_.kind = " << u.tag_enum << "(get_bits(w_, off_ + " << u.body_width << ", " << tw << "));\n";
  o << "    switch (s_.kind) {\n";
  for (size_t m = 0; m < u.fields.size(); ++m) {
    o << "      case " << u.tag_enum << "::" << u.tag_words[m] << ": {\n";
    emit_unpack(u.fields[m], "s_." + u.fields[m].name, "0", o);
    o << "        break;\n      }\n";
  }
  o << "      default: break;\n    }\n    return s_;\n  }\n";
  o << "  std::string describe() const {\n    switch (kind) {\n";
  for (size_t m = 0; m < u.fields.size(); ++m)
    o << "      case " << u.tag_enum << "::" << u.tag_words[m] << ": return \"{" << u.tag_words[m] << " "
      << u.fields[m].name << "=\" + " << describe_expr(u.fields[m], u.fields[m].name) << " + \"}\";\n";
  o << "      default: return std::string(\"{\") + to_string(kind) + \"}\";\n    }\n  }\n";
  o << "};  // " << u.width << " bits\n\n";
}

// The counters rs_core_taps' rs_tap_count(what, index) reads, `what` their
// index here, in both languages: the C++ enum fmt::TapCount names them, the
// SV function returns each one's value (`clocks_q` less a stream's moved and
// waited clocks: the clocks nothing was offered).
struct TapCountKind {
  const char* name;      // the enumerator
  const char* sv_value;  // rs_tap_count's value for it
  const char* index;     // what its index selects
};
constexpr TapCountKind kTapCounts[] = {{"Moved", "n_moved", "a tap"},
                                       {"Waited", "n_waited", "a tap"},
                                       {"Empty", "clocks_q - n_moved - n_waited", "a tap"},
                                       {"Busy", "n_busy", "a tap_unit"},
                                       {"Stalled", "n_stall", "a tap_unit"}};

// The tap list as an X-macro, X(NAME, TYPE, PRODUCER, CONSUMER) in order,
// and as arrays, for the harness, the checker and the sinks.
void write_cpp_taps(const Defs& d, std::ostream& o) {
  if (d.taps.empty()) return;
  o << "// ---------------------------------------------------------------------------\n"
       "// Stream taps: X(NAME, TYPE, PRODUCER, CONSUMER), in stream order\n";
  o << "#define RS_TAPS(X)";
  for (const Tap& t : d.taps) o << " \\\n  X(" << t.name << ", " << t.type << ", " << t.producer << ", " << t.consumer << ")";
  o << "\n";
  o << "enum class Tap : int {";
  for (size_t i = 0; i < d.taps.size(); ++i) o << (i ? ", " : " ") << d.taps[i].name << " = " << i;
  o << " };\n";
  o << "inline constexpr int NUM_TAPS = " << d.taps.size() << ";\n";
  o << "struct TapInfo {\n  const char* name;\n  const char* type;\n  const char* producer;\n  const char* consumer;\n"
       "  const char* comment;\n};\n";
  o << "inline constexpr std::array<TapInfo, " << d.taps.size() << "> TAPS = {{\n";
  for (const Tap& t : d.taps)
    o << "  {\"" << t.name << "\", \"" << t.type << "\", \"" << t.producer << "\", \"" << t.consumer << "\", \""
      << t.comment << "\"},\n";
  o << "}};\n";
  o << "struct TapUnitInfo {\n  const char* name;\n  const char* busy;\n  int in;   // the tap it consumes, -1 if none\n"
       "  int out;  // the tap it produces, -1 if none\n};\n";
  o << "inline constexpr int NUM_TAP_UNITS = " << d.tap_units.size() << ";\n";
  o << "inline constexpr std::array<TapUnitInfo, " << d.tap_units.size() << "> TAP_UNITS = {{\n";
  for (const TapUnit& u : d.tap_units)
    o << "  {\"" << u.name << "\", \"" << u.busy << "\", " << u.in << ", " << u.out << "},\n";
  o << "}};\n";
  o << "// What rs_core_taps' DPI export rs_tap_count(what, index) reads.\nenum class TapCount : int {";
  for (size_t k = 0; k < std::size(kTapCounts); ++k)
    o << (k ? ", " : " ") << kTapCounts[k].name << " = " << k << " /* index: " << kTapCounts[k].index << " */";
  o << " };\n\n";
}

// rs_core_taps: the monitor bound into rs_core beside its functional ports.
// The first lines of a file generated from the tap lines.
void tap_file_header(const std::string& src, std::ostream& o) {
  o << "// Generated from " << src << " by rs_formats_gen. Do not edit: change the tap lines of the .def file.\n//\n";
}

// rs_core_busy: the core holds work while any stream or link offers a beat or
// any tap_unit is busy. rs_core connects it by name (.*), so a new tap, link
// or tap_unit line joins idle_o without an edit of rs_core.
void write_sv_busy(const Defs& d, const std::string& src, std::ostream& o) {
  tap_file_header(src, o);
  o << "// rs_core_busy: rs_core holds work while a beat is offered on any stream of the\n"
       "// tap list or any link, or any tap_unit is busy (rs_core's idle_o, with the\n"
       "// clear's own busy). Instanced in rs_core and connected by name (.*).\n";
  o << "module rs_core_busy (";
  {
    const char* sep = "\n";
    for (const Tap& t : d.taps) { o << sep << "  input  logic " << t.name << "_valid"; sep = ",\n"; }
    for (const Link& l : d.links) { o << sep << "  input  logic " << l.name << "_valid"; sep = ",\n"; }
    for (const TapUnit& u : d.tap_units) { o << sep << "  input  logic " << u.busy; sep = ",\n"; }
    o << sep << "  output logic pipeline_busy\n);\n";
    o << "  assign pipeline_busy = |{";
    sep = "";
    for (const Tap& t : d.taps) { o << sep << t.name << "_valid"; sep = ", "; }
    for (const Link& l : d.links) { o << sep << l.name << "_valid"; sep = ", "; }
    for (const TapUnit& u : d.tap_units) { o << sep << u.busy; sep = ", "; }
    if (*sep == 0) o << "1'b0";
    o << "};\nendmodule\n\n";
  }
}

// rs_core_stalls: a stall injector on every tap, between its producer (NAME_valid,
// NAME_ready, NAME_beat: what rs_core_taps watches) and its consumer
// (NAME_valid_c, NAME_ready_c). rs_core connects it by name (.*).
void write_sv_stalls(const Defs& d, const std::string& src, std::ostream& o) {
  tap_file_header(src, o);
  o << "// rs_core_stalls: a stall injector on every stream of the tap list, for the\n"
       "// harness's stalls inside the pipeline (tied 0 in any other use: each stream\n"
       "// passes through as wires, the flop unread, and synthesis removes both).\n"
       "// tap_stall_i[k] high in a clock holds tap k's beat back in the next clock\n"
       "// (registered, so that the harness's input reaches no stream's combinational\n"
       "// path: the simulator would evaluate those paths again at every input change):\n"
       "// the consumer sees no valid (a gap), the producer no ready (back-pressure), so\n"
       "// no beat moves. A beat the consumer was offered and did not take is never\n"
       "// held back (offered_K_q), so the consumer's side keeps the valid/ready rule\n"
       "// as the producer's does: once offered, a beat stays offered until taken.\n"
       "// The producer's side keeps the tap's names (NAME_valid, NAME_ready), the\n"
       "// consumer's are NAME_valid_c and NAME_ready_c; the beat is the same wire.\n";
  o << "module rs_core_stalls\n  import rs_pkg::*;\n(\n  input  logic                clk_i,\n"
       "  input  logic                rst_ni,\n  input  logic [NUM_TAPS-1:0] tap_stall_i";
  for (const Tap& t : d.taps)
    o << ",\n  input  logic                " << t.name << "_valid,\n  output logic                " << t.name
      << "_ready,\n  output logic                " << t.name << "_valid_c,\n  input  logic                " << t.name
      << "_ready_c";
  o << "\n);\n";
  o << "  logic [NUM_TAPS-1:0] stall_q;\n"
       "  always_ff @(posedge clk_i or negedge rst_ni) begin\n    if (!rst_ni) stall_q <= '0;\n"
       "    else stall_q <= tap_stall_i;\n  end\n";
  for (size_t k = 0; k < d.taps.size(); ++k) {
    const std::string n = d.taps[k].name, q = "offered_" + std::to_string(k) + "_q", h = "hold_" + std::to_string(k);
    o << "\n  // " << n << ": " << d.taps[k].producer << " -> " << d.taps[k].consumer << "\n";
    o << "  logic " << q << ", " << h << ";\n";
    o << "  assign " << h << " = stall_q[" << k << "] && !" << q << ";\n";
    o << "  assign " << n << "_valid_c = " << n << "_valid && !" << h << ";\n";
    o << "  assign " << n << "_ready   = " << n << "_ready_c && !" << h << ";\n";
    o << "  always_ff @(posedge clk_i or negedge rst_ni) begin\n    if (!rst_ni) " << q << " <= 1'b0;\n    else "
      << q << " <= " << n << "_valid_c && !" << n << "_ready_c;\n  end\n";
  }
  o << "endmodule\n";
}

void write_sv_taps(const Defs& d, const std::string& src, std::ostream& o) {
  tap_file_header(src, o);
  o << "// rs_core_taps: bound into rs_core (the bind at the end), it watches every stream\n"
       "// boundary of the tap list beside the core's functional ports: each beat that\n"
       "// moves goes to the harness through the DPI function rs_tap_NAME, and counters\n"
       "// keep, per stream, the clocks a beat moved, waited (valid, not ready) and\n"
       "// nothing was offered, and per tap_unit the clocks it was busy and stalled\n"
       "// (busy while its output waits). rs_tap_count(what, index) reads them. Each\n"
       "// stream's valid/ready rule is asserted here too (u_check_NAME, rs_stream_check).\n";
  o << "/* verilator tracing_off */\n";
  o << "module rs_core_taps\n  import rs_pkg::*;\n(\n  input logic clk_i,\n  input logic rst_ni";
  for (const Tap& t : d.taps)
    o << ",\n  input logic " << t.name << "_valid,\n  input logic " << t.name << "_ready,\n  input " << t.type << " "
      << t.name << "_beat";
  for (const Link& l : d.links)
    o << ",\n  input logic " << l.name << "_valid,\n  input logic " << l.name << "_ready,\n  input " << l.type << " "
      << l.name << "_beat";
  for (const TapUnit& u : d.tap_units) o << ",\n  input logic " << u.busy;
  o << ",\n  input logic idle_o";
  std::vector<std::string> src_ens;  // each once, in the order of the taps and links
  const auto add_src_en = [&](const std::string& e) {
    if (!e.empty() && std::find(src_ens.begin(), src_ens.end(), e) == src_ens.end()) src_ens.push_back(e);
  };
  for (const Tap& t : d.taps) add_src_en(t.src_en);
  for (const Link& l : d.links) add_src_en(l.src_en);
  for (const std::string& e : src_ens) o << ",\n  input logic " << e;
  o << "\n);\n\n";
  for (const Tap& t : d.taps)
    o << "  import \"DPI-C\" function void rs_tap_" << t.name << "(input bit [$bits(" << t.type
      << ")-1:0] beat);  // " << t.producer << " -> " << t.consumer << "\n";
  // Without a sink the harness reads of a primitive (a beat whose MSB, the
  // union's kind, is 0) no more than its top 64 bits: rs_tap_head hands those
  // alone (tap: the tap's index), and rs_tap_NAME the beats of a sink and the
  // tokens. rs_tap_full, asked once a clock, says which.
  o << "  import \"DPI-C\" function bit rs_tap_full();  // 1: every beat whole\n"
       "  import \"DPI-C\" function void rs_tap_head(input int tap, input bit [63:0] head);\n";
  for (size_t i = 0; i < d.taps.size(); ++i)
    o << "  localparam int HeadLo" << i << " = $bits(" << d.taps[i].type << ") > 64 ? $bits(" << d.taps[i].type
      << ") - 64 : 0;  // tap " << i << "'s head: its bits from here up\n";
  const size_t nt = d.taps.size(), nu = std::max<size_t>(d.tap_units.size(), 1);
  o << "\n  localparam int NumTaps = " << nt << ";\n  localparam int NumUnits = " << nu << ";\n";
  // A register of its own per counter, stepped only when its event happens:
  // an array written element by element goes through delayed copies that a
  // simulator clears every clock (an unpacked array a copy per element, a
  // packed one the whole array). The clocks nothing was offered on a stream
  // are the clocks since reset less those a beat moved or waited.
  // rs_tap_count (below) reads them.
  const auto ctr = [](const char* kind, size_t i) { return std::string(kind) + "_" + std::to_string(i) + "_q"; };
  o << "  // moved_I_q: a beat moved; waited_I_q: valid, not ready (I: a tap)\n";
  for (size_t i = 0; i < nt; ++i) o << "  logic [63:0] " << ctr("moved", i) << ", " << ctr("waited", i) << ";\n";
  o << "  // busy_I_q: the unit holds work; stall_I_q: ... and its output waits (I: a tap_unit)\n";
  for (size_t i = 0; i < d.tap_units.size(); ++i)
    o << "  logic [63:0] " << ctr("busy", i) << ", " << ctr("stall", i) << ";\n";
  o << "  logic [63:0] clocks_q;  // clocks since reset\n";
  o << "  logic [NumTaps-1:0] valid, ready;\n  logic [NumUnits-1:0] busy;\n";
  for (size_t i = 0; i < nt; ++i)
    o << "  assign valid[" << i << "] = " << d.taps[i].name << "_valid;\n  assign ready[" << i << "] = " << d.taps[i].name
      << "_ready;\n";
  if (d.tap_units.empty()) o << "  assign busy = '0;\n";
  for (size_t i = 0; i < d.tap_units.size(); ++i) o << "  assign busy[" << i << "] = " << d.tap_units[i].busy << ";\n";
  o << "\n  // The valid/ready rule on every tapped stream (rs_stream_check's assertions).\n";
  for (const Tap& t : d.taps)
    o << "  rs_stream_check #(\n    .data_t(" << t.type << ")\n  ) u_check_" << t.name << " (\n    .clk_i, .rst_ni, .valid_i("
      << t.name << "_valid), .ready_i(" << t.name << "_ready), .data_i(" << t.name << "_beat),\n    .src_en_i("
      << (t.src_en.empty() ? "1'b1" : t.src_en) << ")\n  );\n";
  if (!d.links.empty()) o << "\n  // ... and on every link of the .def (no beats reported, nothing counted).\n";
  for (const Link& l : d.links)
    o << "  rs_stream_check #(\n    .data_t(" << l.type << ")\n  ) u_check_" << l.name << " (  // " << l.comment
      << "\n    .clk_i, .rst_ni, .valid_i(" << l.name << "_valid), .ready_i(" << l.name << "_ready), .data_i(" << l.name
      << "_beat),\n    .src_en_i(" << (l.src_en.empty() ? "1'b1" : l.src_en) << ")\n  );\n";
  o << "\n  // rs_core's idle_o is low while any tap_unit is busy (rs_core_busy's term).\n"
       "  always_ff @(posedge clk_i) begin\n"
       "    assert (!(idle_o && busy != '0))\n"
       "      else $error(\"rs_core: idle_o while a tap_unit is busy (busy %b)\", busy);\n"
       "  end\n";
  o << "\n  always_ff @(posedge clk_i or negedge rst_ni) begin\n    if (!rst_ni) begin\n";
  for (size_t i = 0; i < nt; ++i) o << "      " << ctr("moved", i) << " <= '0;\n      " << ctr("waited", i) << " <= '0;\n";
  for (size_t i = 0; i < d.tap_units.size(); ++i)
    o << "      " << ctr("busy", i) << " <= '0;\n      " << ctr("stall", i) << " <= '0;\n";
  o << "      clocks_q <= '0;\n    end else begin\n";
  o << "      automatic bit full = rs_tap_full();\n";
  for (size_t i = 0; i < nt; ++i) {
    const Tap& t = d.taps[i];
    const std::string msb = "$bits(" + t.type + ")-1";
    o << "      if (" << t.name << "_valid && " << t.name << "_ready) begin\n"
      << "        if (full || " << t.name << "_beat[" << msb << "]) rs_tap_" << t.name << "(" << t.name << "_beat);\n"
      << "        else rs_tap_head(" << i << ", 64'(" << t.name << "_beat[" << msb << ":HeadLo" << i << "]));\n"
      << "      end\n";
  }
  o << "      clocks_q <= clocks_q + 1'b1;\n";
  for (size_t i = 0; i < nt; ++i) {
    o << "      if (valid[" << i << "] && ready[" << i << "])  " << ctr("moved", i) << " <= " << ctr("moved", i)
      << " + 1'b1;\n";
    o << "      if (valid[" << i << "] && !ready[" << i << "]) " << ctr("waited", i) << " <= " << ctr("waited", i)
      << " + 1'b1;\n";
  }
  for (size_t i = 0; i < d.tap_units.size(); ++i) {
    const TapUnit& u = d.tap_units[i];
    o << "      if (busy[" << i << "]) " << ctr("busy", i) << " <= " << ctr("busy", i) << " + 1'b1;\n";
    if (u.out >= 0)
      o << "      if (busy[" << i << "] && valid[" << u.out << "] && !ready[" << u.out << "]) " << ctr("stall", i)
        << " <= " << ctr("stall", i) << " + 1'b1;\n";
  }
  o << "    end\n  end\n\n";
  o << "  // what: fmt::TapCount of the C++ header;";
  for (size_t k = 0; k < std::size(kTapCounts); ++k)
    o << " " << k << " " << kTapCounts[k].name << " (index: " << kTapCounts[k].index << ")" << (k + 1 < std::size(kTapCounts) ? "," : "\n");
  o << "  export \"DPI-C\" function rs_tap_count;\n";
  o << "  function automatic longint unsigned rs_tap_count(input int what, input int index);\n"
       "    longint unsigned n_moved, n_waited, n_busy, n_stall;\n"
       "    n_moved = 0;\n    n_waited = 0;\n    n_busy = 0;\n    n_stall = 0;\n"
       "    case (index)\n";
  for (size_t i = 0; i < std::max(nt, d.tap_units.size()); ++i) {
    o << "      " << i << ": begin\n";
    if (i < nt) o << "        n_moved = " << ctr("moved", i) << ";\n        n_waited = " << ctr("waited", i) << ";\n";
    if (i < d.tap_units.size())
      o << "        n_busy = " << ctr("busy", i) << ";\n        n_stall = " << ctr("stall", i) << ";\n";
    o << "      end\n";
  }
  o << "      default: ;\n    endcase\n    case (what)\n";
  for (size_t k = 0; k < std::size(kTapCounts); ++k)
    o << "      " << k << ": return " << kTapCounts[k].sv_value << ";  // " << kTapCounts[k].name << "\n";
  o << "      default: return 0;\n    endcase\n  endfunction\n\n";
  o << "endmodule\n/* verilator tracing_on */\n\n";
  o << "bind rs_core rs_core_taps u_taps (.*);\n";
}

void write_cpp(const Defs& d, const std::string& src, std::ostream& o) {
  o << "// Generated from " << src << " by rs_formats_gen. Do not edit: change the .def file.\n";
  o << R"(#pragma once

#include <array>
#include <algorithm>
#include <climits>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rs::fmt {

// ---------------------------------------------------------------------------
// Bit access into a packed vector of 32-bit words, word 0 holding bits 31:0,
// the layout of a Verilator port wider than 64 bits.
// A field of up to 64 bits spans up to three words; each is read or written
// once, under a mask (the harness unpacks every beat that moves).
inline void put_bits(uint32_t* w, int off, int width, uint64_t v) {
  for (int i = 0; i < width;) {
    const int b = off + i, sh = b % 32, n = 32 - sh < width - i ? 32 - sh : width - i;
    const uint32_t m = uint32_t(((uint64_t(1) << n) - 1) << sh);
    w[b / 32] = (w[b / 32] & ~m) | (uint32_t((v >> i) << sh) & m);
    i += n;
  }
}
inline uint64_t get_bits(const uint32_t* w, int off, int width) {
  uint64_t v = 0;
  for (int i = 0; i < width;) {
    const int b = off + i, sh = b % 32, n = 32 - sh < width - i ? 32 - sh : width - i;
    v |= ((uint64_t(w[b / 32]) >> sh) & ((uint64_t(1) << n) - 1)) << i;
    i += n;
  }
  return v;
}
// The low width bits of v as a signed number (bits above width are ignored).
inline int64_t sign_extend(uint64_t v, int width) {
  if (width >= 64) return int64_t(v);
  v &= (uint64_t(1) << width) - 1;
  uint64_t m = uint64_t(1) << (width - 1);
  return int64_t((v ^ m) - m);
}
// A value that does not fit its field is a bug upstream, never wrapped silently.
inline void check_fits(bool ok, const char* where, int64_t v) {
  if (!ok) throw std::logic_error(std::string("value ") + std::to_string(v) + " does not fit " + where);
}
inline uint64_t fit_signed(int64_t v, int width, const char* where) {
  if (width < 64) check_fits(v >= -(int64_t(1) << (width - 1)) && v < (int64_t(1) << (width - 1)), where, v);
  return width >= 64 ? uint64_t(v) : uint64_t(v) & ((uint64_t(1) << width) - 1);
}
inline uint64_t fit_unsigned(uint64_t v, int width, const char* where) {
  if (width < 64) check_fits(v < (uint64_t(1) << width), where, int64_t(v));
  return v;
}

// ---------------------------------------------------------------------------
// Constants
)";
  for (const Const& c : d.consts)
    o << "inline constexpr int64_t " << c.name << " = " << c.value << ";" << comment_suffix(c.comment) << "\n";
  o << "\n// ---------------------------------------------------------------------------\n// Enums\n";
  for (const Enum& e : d.enums) {
    o << "enum class " << e.name << " : uint32_t {\n";
    for (const EnumValue& v : e.values) o << "  " << v.name << " = " << v.value << "," << comment_suffix(v.comment) << "\n";
    o << "};\n";
    o << "inline constexpr int " << e.name << "_WIDTH = " << e.width << ";\n";
    // Every value, in the .def's order (for code that enumerates them: tests, the fuzzer).
    o << "inline constexpr std::array<" << e.name << ", " << e.values.size() << "> " << e.name << "_VALUES = {";
    for (size_t i = 0; i < e.values.size(); ++i) o << (i ? ", " : "") << e.name << "::" << e.values[i].name;
    o << "};\n";
    o << "inline const char* to_string(" << e.name << " v) {\n  switch (v) {\n";
    for (const EnumValue& v : e.values) o << "    case " << e.name << "::" << v.name << ": return \"" << v.name << "\";\n";
    o << "  }\n  return \"?\";\n}\n\n";
  }
  o << "// ---------------------------------------------------------------------------\n// Tables: one array per column, indexed by row\n";
  for (const Table& t : d.tables) {
    o << "// Table " << t.prefix << ": " << t.comment << "\n";
    o << "inline constexpr std::array<const char*, " << t.count << "> " << t.prefix << "_NAME = {";
    for (size_t r = 0; r < t.rows.size(); ++r) o << (r ? ", " : "") << "\"" << t.rows[r].name << "\"";
    o << "};\n";
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const Column& col = t.columns[c];
      const std::string type = col.enum_name.empty() ? "int64_t" : col.enum_name;
      o << "inline constexpr std::array<" << type << ", " << t.count << "> " << t.prefix << "_" << col.name << " = {";
      for (size_t r = 0; r < t.rows.size(); ++r)
        o << (r ? ", " : "")
          << (col.enum_name.empty() ? std::to_string(t.rows[r].values[c]) : col.enum_name + "::" + t.rows[r].words[c]);
      o << "};" << comment_suffix(col.comment) << "\n";
    }
    o << "\n";
  }
  o << "// ---------------------------------------------------------------------------\n// Packed structs\n";
  for (const Struct& s : d.structs) {
    if (s.is_union) {
      write_cpp_union(s, o);
      continue;
    }
    o << "struct " << s.name << " {" << comment_suffix(s.comment) << "\n";
    o << "  static constexpr int WIDTH = " << s.width << ";\n";
    o << "  static constexpr int WORDS = " << (s.width + 31) / 32 << ";\n";
    for (const Field& f : s.fields) o << "  " << cpp_type(f) << " " << f.name << "{};" << comment_suffix(f.comment) << "\n";
    o << "\n  bool operator==(const " << s.name << "&) const = default;\n";
    // pack
    o << "  // Writes the struct at bit offset off of w (the RTL's packed layout).\n";
    o << "  void pack(uint32_t* w_, int off_ = 0) const {\n";
    for (const Field& f : s.fields) {
      int n = f.count ? f.count : 1;
      for (int i = 0; i < n; ++i) {
        std::string source = f.name;
        if (f.count) source.append("[").append(std::to_string(i)).append("]");
        emit_pack(f, source, std::to_string(f.offset + i * f.width), s.name + "." + f.name, o);
      }
    }
    o << "  }\n";
    // unpack
    o << "  // Reads the struct from bit offset off of w.\n";
    o << "  static " << s.name << " unpack(const uint32_t* w_, int off_ = 0) {\n    " << s.name << " s_;\n";
    for (const Field& f : s.fields) {
      int n = f.count ? f.count : 1;
      for (int i = 0; i < n; ++i) {
        std::string target = "s_." + f.name;
        if (f.count) target.append("[").append(std::to_string(i)).append("]");
        emit_unpack(f, target, std::to_string(f.offset + i * f.width), o);
      }
    }
    o << "    return s_;\n  }\n";
    // one field alone, for readers that need a few fields of a wide struct
    for (const Field& f : s.fields) {
      if (f.count || f.kind == Kind::Struct) continue;
      o << "  static " << cpp_type(f) << " unpack_" << f.name << "(const uint32_t* w_, int off_ = 0) {\n    "
        << cpp_type(f) << " v_;\n";
      emit_unpack(f, "v_", std::to_string(f.offset), o);
      o << "    return v_;\n  }\n";
    }
    // describe
    o << "  // One line naming every field, for mismatch reports.\n";
    o << "  std::string describe() const {\n    std::string t_ = \"{\";\n";
    bool first = true;
    for (const Field& f : s.fields) {
      int n = f.count ? f.count : 1;
      for (int i = 0; i < n; ++i) {
        std::string ref = f.name;
        if (f.count) ref.append("[").append(std::to_string(i)).append("]");
        std::string label = (first ? "" : " ") + ref + "=";
        first = false;
        if (f.kind == Kind::Struct) o << "    t_ += \"" << label << "\" + " << ref << ".describe();\n";
        else if (f.kind == Kind::Enum) o << "    t_ += std::string(\"" << label << "\") + to_string(" << ref << ");\n";
        else o << "    t_ += \"" << label << "\" + std::to_string(" << ref << ");\n";
      }
    }
    o << "    return t_ + \"}\";\n  }\n";
    o << "};  // " << s.width << " bits\n\n";
    if (s.has_reset) {
      o << "// " << s.name << " after reset: the fields' reset= values in rs_formats.def, every other field 0.\n";
      o << "constexpr " << s.name << " " << reset_fn(s.name) << "() {\n  " << s.name << " s_;\n";
      for (const Field& f : s.fields) {
        if (!resets_field(d, f)) continue;
        o << "  s_." << f.name << " = ";
        if (f.kind == Kind::Struct) o << reset_fn(f.type_name) << "()";
        else if (f.kind == Kind::Enum) o << f.type_name << "::" << enum_value_name(d, f, f.reset_value);
        else if (f.kind == Kind::Signed) o << "int64_t(" << f.reset_value << ")";
        else o << "uint64_t(" << f.reset_value << "u)";
        o << ";\n";
      }
      o << "  return s_;\n}\n";
      o << "inline constexpr " << s.name << " " << reset_const(s.name) << " = " << reset_fn(s.name) << "();\n\n";
    }
  }
  write_cpp_taps(d, o);
  o << "}  // namespace rs::fmt\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> vars;
  std::vector<std::string> files;
  std::string taps_path, busy_path, stalls_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--taps" && i + 1 < argc) {
      taps_path = argv[++i];
    } else if (a == "--busy" && i + 1 < argc) {
      busy_path = argv[++i];
    } else if (a == "--stalls" && i + 1 < argc) {
      stalls_path = argv[++i];
    } else if (a.rfind("-D", 0) == 0) {
      const size_t eq = a.find('=');
      if (eq == std::string::npos || eq == 2 || !is_ident(a.substr(2, eq - 2))) {
        std::cerr << "rs_formats_gen: error: '" << a << "': want -DNAME=VALUE\n";
        return 2;
      }
      vars[a.substr(2, eq - 2)] = a.substr(eq + 1);
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != 3) {
    std::cerr << "usage: rs_formats_gen [-DNAME=VALUE ...] [--taps OUT_TAPS.sv] [--busy OUT_BUSY.sv] [--stalls OUT_STALLS.sv] FORMATS.def OUT_PKG.sv OUT_HEADER.hpp\n";
    return 2;
  }
  try {
    Defs d = parse(files[0], vars);
    std::string src = "rtl/rs_formats.def";
    for (size_t i = 0; i < d.included.size(); ++i) src += (i ? ", rtl/" : " (with rtl/") + d.included[i];
    if (!d.included.empty()) src += ")";
    std::ostringstream sv, cpp, taps, busy, stalls;
    write_sv(d, src, sv);
    write_cpp(d, src, cpp);
    std::vector<std::pair<std::string, std::string>> outs = {{files[1], sv.str()}, {files[2], cpp.str()}};
    if (!taps_path.empty()) {
      if (d.taps.empty()) throw Error("--taps " + taps_path + ": the .def has no tap lines");
      write_sv_taps(d, src, taps);
      outs.push_back({taps_path, taps.str()});
    }
    if (!busy_path.empty()) {
      if (d.taps.empty()) throw Error("--busy " + busy_path + ": the .def has no tap lines");
      write_sv_busy(d, src, busy);
      outs.push_back({busy_path, busy.str()});
    }
    if (!stalls_path.empty()) {
      if (d.taps.empty()) throw Error("--stalls " + stalls_path + ": the .def has no tap lines");
      write_sv_stalls(d, src, stalls);
      outs.push_back({stalls_path, stalls.str()});
    }
    // Write only when the text changes, so that an unchanged .def rebuilds nothing.
    for (const auto& [path, text] : outs) {
      std::ifstream old(path);
      std::stringstream oldtext;
      oldtext << old.rdbuf();
      if (old && oldtext.str() == text) continue;
      std::ofstream out(path + ".tmp");
      out << text;
      out.close();
      if (!out || std::rename((path + ".tmp").c_str(), path.c_str()) != 0)
        throw Error(path + ": cannot write");
    }
  } catch (const Error& e) {
    std::cerr << "rs_formats_gen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
