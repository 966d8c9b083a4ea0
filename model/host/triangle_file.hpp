// Text files of clip-space triangle streams.
//
// Format, one statement per line, tokens separated by blanks:
//   # comment                 from a '#' to the end of the line, whole lines or after a statement;
//                             blank lines too; a UTF-8 byte-order mark at the start is skipped
//   viewport W H              exactly once, before any triangle; 1 <= W, H <= 4096
//   cull back | cull none     optional, at most once, before any triangle: the first draw's culling
//   draw [KEY=VALUE ...]      opens a draw: the triangles after it, up to the next draw line, are
//                             drawn with its state (keys in any order, each at most once; a key left
//                             out takes its default):
//                               cull=none|back|front            default none
//                               depth=off|never|less|equal|lequal|greater|notequal|gequal|always
//                                                               default less
//                               zwrite=0|1                      default 1
//                               cwrite=none|LETTERS of rgba     default rgba (the channels written)
//                               attrs=all|NAME,NAME,...         default all: groups (depth, rhw, color,
//                                                               texcoord, normal, generic) or rows of
//                                                               the build's attribute table (Z, R, ...)
//                             Triangles before the first draw line are a draw of the defaults.
//                             'cull' and 'draw' lines do not mix.
//   tri x0 y0 z0 w0 x1 y1 z1 w1 x2 y2 z2 w2 [r0 g0 b0 a0 r1 g1 b1 a1 r2 g2 b2 a2]
// Triangles are in draw order, positions in clip space (any w: the clipper
// takes what lies outside the view volume), colours in
// [0, 1], white when omitted. Texture coordinates, normals and generic values
// have no columns yet: every vertex read gets those of derive_surface_values(),
// a fixed function of its position (the writer writes none, so a stream from
// a surface reads back with these instead). Numbers are read as doubles (a leading '+' is
// allowed; a value too small for a double reads as 0) and positions are kept
// as doubles, so every value of the hardware's input format reads back
// exactly. The writer prints positions with %.17g and colours with %.9g,
// enough digits for each to read back bit-exactly. Bytes that are not
// printable are shown escaped (\xNN) in messages.
#pragma once

#include "host/clip_stream.hpp"

#include <stdexcept>
#include <string>
#include <string_view>

namespace rs {

// A malformed input file; the message names "file:line" and the problem.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `stream` to `path`. Throws std::runtime_error on any I/O failure,
// having removed what it wrote. (Publishing it all or nothing, together with
// a run's other outputs, is OutputFile's job: write to its staging path.)
void write_triangle_file(const std::string& path, const ClipStream& stream);

// Reads a triangle file. Throws InputError if it cannot be read or is
// malformed. A file without triangles gives an empty stream.
ClipStream read_triangle_file(const std::string& path);

// `s` for a message: printable ASCII as it is, every other byte as \xNN
// (a tab as \t), so that NUL bytes, control characters and stray binary
// never reach the terminal raw.
std::string printable(std::string_view s);

}  // namespace rs
