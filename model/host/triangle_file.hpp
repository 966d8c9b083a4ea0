// Text files of clip-space triangle streams.
//
// Format, one statement per line, tokens separated by blanks:
//   # comment                 (a line whose first non-blank is '#'; blank lines too)
//   viewport W H              exactly once, before any triangle; 1 <= W, H <= 4096
//   cull back | cull none     optional, at most once, before any triangle
//   tri x0 y0 z0 w0 x1 y1 z1 w1 x2 y2 z2 w2 [r0 g0 b0 a0 r1 g1 b1 a1 r2 g2 b2 a2]
// Triangles are in draw order, positions in clip space (any w: the clipper
// takes what lies outside the view volume), colours in
// [0, 1], white when omitted. The writer prints floats with %.9g, enough
// digits for every float to read back bit-exactly.
#pragma once

#include "host/clip_stream.hpp"

#include <stdexcept>
#include <string>

namespace rs {

// A malformed input file; the message names "file:line" and the problem.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `stream` to `path` atomically (to path + ".tmp", then renamed over
// path). Throws std::runtime_error on any I/O failure.
void write_triangle_file(const std::string& path, const ClipStream& stream);

// Reads a triangle file. Throws InputError if it cannot be read or is
// malformed. A file without triangles gives an empty stream.
ClipStream read_triangle_file(const std::string& path);

}  // namespace rs
