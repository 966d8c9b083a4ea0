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
//                                                               texcoord, normal, generic, light,
//                                                               view) or rows of
//                                                               the build's attribute table (Z, R, ...)
//                             and the draw's texturing (TexDraw in clip_stream.hpp):
//                               tex=off|replace|modulate        default off (the combine)
//                               texture=INDEX                   default 0; a texture line above defines it
//                               filter=nearest|bilinear|nearest_mip_nearest|bilinear_mip_nearest|trilinear
//                                                               default trilinear
//                               wrap=repeat|clamp|mirror        both axes, or wrapu=... and wrapv=...
//                                                               each (not with wrap); default repeat
//                               lod_bias=X lod_min=X lod_max=X  levels in [-128, 127.99609375]; defaults
//                                                               0, -128, 127.99609375
//                               proj=persp|affine               default persp
//                             and its blending (BlendDraw in clip_stream.hpp):
//                               blend=off|alpha|add|SRC,DST|SRC,DST,SRC_A,DST_A
//                                                               default off; factors zero, one,
//                                                               src_alpha, one_minus_src_alpha,
//                                                               dst_alpha, one_minus_dst_alpha
//                             A draw that textures (tex= not off) needs its texture defined above.
//                             Triangles before the first draw line are a draw of the defaults.
//                             'cull' and 'draw' lines do not mix.
//   texture INDEX checker LOG2W LOG2H CELL C0 C1 [levels=N]
//   texture INDEX file PATH [levels=N]
//                             defines texture INDEX, before any triangle; INDEX counts 0, 1, 2, ...
//                             in order, at most TEX_DESCS textures. checker: a 2^LOG2W x 2^LOG2H
//                             checkerboard of CELL x CELL squares (host::checker_texture), C0 at
//                             (0, 0); C0 and C1 exactly 8 hex digits, the RGBA8 texel with R in
//                             bits 7:0, so AABBGGRR (ff0000ff: opaque red). file: an image
//                             (host::load_texture), PATH one word without blanks or '#', relative
//                             to the triangle file's folder unless absolute. levels=N: the first N
//                             levels of the pyramid (default the full pyramid).
//   tri x0 y0 z0 w0 x1 y1 z1 w1 x2 y2 z2 w2 [r0 g0 b0 a0 r1 g1 b1 a1 r2 g2 b2 a2]
//       [uv u0 v0 u1 v1 u2 v2] [normal x0 y0 z0 x1 y1 z1 x2 y2 z2] [generic a0 b0 c0 a1 b1 c1 a2 b2 c2]
//       [light x0 y0 z0 x1 y1 z1 x2 y2 z2] [view x0 y0 z0 x1 y1 z1 x2 y2 z2]
// Triangles are in draw order, positions in clip space (any w: the clipper
// takes what lies outside the view volume), colours in [0, 1], white when
// omitted. The other per-vertex values follow as groups, each after its word,
// in any order, each at most once: texture coordinates (uv, in [-16, 16)),
// normals (in [-1, 1]), generic values (in [0, 1]), the directions towards
// the light and the eye (light, view, in [-1, 1]). A group left out gives
// the line's vertices those of derive_surface_values(), a fixed function of
// the position ((0, 0, 1) for light and view, ClipVertex's defaults), so a
// file without groups reads as before; the writer writes light and view
// only for a triangle that has other values. Numbers are read as
// doubles (a leading '+' is allowed; a value too small for a double reads as
// 0) and positions are kept as doubles, so every value of the hardware's
// input format reads back exactly.
// The writer writes the textures (each needs its Texture::source, which
// checker_texture and load_texture set; a file's path is written absolute),
// every draw line with its settings up to attrs and those of its texturing
// that differ from the defaults (an untextured stream's file is as before),
// and every triangle with its colours and all three groups. It prints
// positions and levels of detail with %.17g and the other values with %.9g,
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
