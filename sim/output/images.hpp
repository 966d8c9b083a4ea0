// Image writers for a rendered rs::Frame, built on OpenImageIO.
//
// File formats are chosen so a reader gets the simulator's values back
// exactly: colour as RGBA8 PNG, depth as 32-bit float TIFF, ids and
// overdraw as 32-bit unsigned TIFF. Heat maps are PNGs for people to look
// at, not for reading values back.
//
// Conventional names inside an output directory: color.png, depth.tif,
// ids.tif, overdraw.tif, overdraw.png (heat map), diff.png.
//
// Every writer throws std::runtime_error naming the path and carrying
// OpenImageIO's error message if the file cannot be written, and also if the
// inputs are inconsistent (a frame whose planes do not match its size).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "frame.hpp"

namespace rs {

// Writes frame.color as a 4-channel 8-bit PNG, bytes exactly as packed
// (R = bits 7:0 ... A = bits 31:24). Alpha is stored unassociated, so the
// colour bytes are not divided by alpha on the way out.
void write_color_png(const std::string& path, const Frame& frame);

// Writes the frames' colour (RGB; every frame the size of the first) as an
// animated GIF that a browser plays in a loop, `fps` frames a second
// (OpenImageIO's GIF writer: each frame reduced to its own 256-colour
// palette). A failed write leaves no file.
void write_animation_gif(const std::string& path, const std::vector<Frame>& frames, int fps);

// Writes frame.depth as a 1-channel 32-bit float TIFF holding
// depth24 / (2^24 - 1), so 0 is the near plane and 1.0 the far one. Bits
// 31:24 of each depth word are ignored. The file is TIFF whatever the
// extension; by convention it is named depth.tif.
void write_depth(const std::string& path, const Frame& frame);

// The float write_depth stores for a 24-bit depth word: the nearest float to
// (depth & 0xFFFFFF) / (2^24 - 1). Exposed so readers and tests agree on it.
float depth_to_float(uint32_t depth24);

// Writes `values` (row-major, row 0 on top, values.size() == w * h) as a
// 1-channel 32-bit unsigned integer TIFF, which keeps every value exact
// (ids.tif, overdraw.tif). The file is TIFF whatever the extension.
void write_u32_image(const std::string& path, int w, int h, const std::vector<uint32_t>& values);

// An 8-bit RGB colour.
using Rgb8 = std::array<uint8_t, 3>;

// The heat-map colour of `value` on a scale whose top is `max_value`:
// black for 0, and for 1..max_value a piecewise-linear approximation of the
// 'inferno' colour map from a visible dark purple up to pale yellow at
// max_value. Values above max_value clamp to the top. The smallest non-zero
// value is kept clearly distinct from black so that "one fragment" or "one
// LSB of difference" is never mistaken for "nothing".
Rgb8 heat_color(uint32_t value, uint32_t max_value);

// Writes `values` (w * h, row-major) as an RGB PNG heat map scaled so the
// largest value is the top of the colour map (all zeros: all black).
// With `color_bar`, a strip showing the colour map from 0 (left) to the
// maximum (right) is added below the image, making it taller than h; the
// default keeps the image pixel-aligned with the frame.
void write_heatmap_png(const std::string& path, int w, int h, const std::vector<uint32_t>& values,
                       bool color_bar = false);

// What differs between two frames of the same size, over colour, depth and
// ids (overdraw is a rasterizer statistic, not part of the picture, and is
// not compared).
struct DiffSummary {
  int width = 0;
  int height = 0;
  size_t differing_pixels = 0;  // pixels where colour, depth or id differ
  size_t color_differing = 0;   // ... where the RGBA8 colour differs
  size_t depth_differing = 0;   // ... where the 24-bit depth differs
  size_t id_differing = 0;      // ... where the triangle id differs

  // The first differing pixel in raster order (row 0 first, then x), or -1
  // when the frames are identical; its values in each frame.
  int first_x = -1;
  int first_y = -1;
  uint32_t first_color_a = 0, first_color_b = 0;
  uint32_t first_depth_a = 0, first_depth_b = 0;
  uint32_t first_id_a = 0, first_id_b = 0;

  uint32_t max_channel_diff = 0;  // largest |a - b| of one colour channel, 0..255
  uint32_t max_depth_diff = 0;    // largest |a - b| of depth, in 24-bit units

  bool identical() const { return differing_pixels == 0; }
};

// The per-pixel heat the diff heat map shows, 0..255: the largest absolute
// difference of the four colour channels, raised to the depth difference
// scaled to 8 bits (at least 1 when depth differs at all), and 255 when the
// ids differ, because a different triangle winning the pixel is a
// structural difference however similar the colours are. 0 exactly when
// colour, depth and id all agree. `index` must be valid in both frames'
// colour, depth and ids planes (diff_frames checks that for a whole frame).
uint32_t pixel_diff_heat(const Frame& a, const Frame& b, size_t index);

// Compares two frames without writing anything. Throws std::runtime_error if
// they differ in size or a plane does not match its frame's size.
DiffSummary diff_frames(const Frame& a, const Frame& b);

// diff_frames, and writes a heat map of pixel_diff_heat on a fixed 0..255
// scale (so maps from different runs are comparable; identical: all black).
DiffSummary write_diff_heatmap_png(const std::string& path, const Frame& a, const Frame& b);

}  // namespace rs
