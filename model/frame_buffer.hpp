// The frame buffer of rtl/rs_core.sv: the depth and colour memories (rs_ram,
// rs_ram_bw) and their flag memories of the fast clear (rtl/rs_tile_pkg.sv),
// as rs_depth, rs_color_write, rs_clear and rs_rop read and write them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rs_formats.hpp"

namespace rs {

// The frame buffer memories, addressed y * MAX_FB_DIM + x as in the RTL, and
// beside each its flag memory (the fast clear): a "written since the clear"
// bit per pixel, bit tile_bit(a) of word tile_word(a), a word per tile of
// CLEAR_TILE_DIM x CLEAR_TILE_DIM pixels (rtl/rs_tile_pkg.sv). A pixel whose
// flag is 0 holds the clear value of the last clear, whatever its memory
// word has. A frame buffer never cleared has every flag set: it reads as its
// memories. The colour buffer has a flag per channel (COLOR_CHANNELS words
// per tile, channel c's at COLOR_CHANNELS tile_word(a) + c), so that a write
// of some channels leaves the others as they were.
struct FrameBuffer {
  static_assert(fmt::CLEAR_WORD_BITS <= 64, "a flag word is a uint64_t here");
  static constexpr size_t CH = size_t(fmt::COLOR_CHANNELS);
  static constexpr uint64_t ALL_FLAGS =
      fmt::CLEAR_WORD_BITS == 64 ? ~uint64_t(0) : (uint64_t(1) << fmt::CLEAR_WORD_BITS) - 1;

  std::vector<uint32_t> color;        // RGBA8, R in bits 7:0
  std::vector<uint32_t> depth;        // UNORM24
  std::vector<uint64_t> color_flags;  // COLOR_CHANNELS words per tile, channel c at CH tile_word + c
  std::vector<uint64_t> depth_flags;
  uint32_t clear_color = 0;           // rs_clear's values of the last clear
  uint32_t clear_depth = 0;

  FrameBuffer() : FrameBuffer(uint64_t(1) << fmt::FB_DIM_BITS) {}
  // Only the first rows rows (all a viewport of that height addresses), and their tiles.
  explicit FrameBuffer(uint64_t rows)
      : color(size_t(rows) << fmt::FB_DIM_BITS),
        depth(size_t(rows) << fmt::FB_DIM_BITS),
        color_flags((size_t(tile_rows(rows)) << fmt::CLEAR_TILE_DIM_BITS) * CH, ALL_FLAGS),
        depth_flags(size_t(tile_rows(rows)) << fmt::CLEAR_TILE_DIM_BITS, ALL_FLAGS) {}
  static size_t addr(uint64_t x, uint64_t y) { return size_t((y << fmt::FB_DIM_BITS) | x); }
  // Tiles covering n pixels along x or y: ceil(n / CLEAR_TILE_DIM).
  static uint64_t tile_rows(uint64_t n) { return (n + fmt::CLEAR_TILE_DIM - 1) >> fmt::CLEAR_TILE_BITS; }
  // The flag word of pixel address a, {y / DIM, x / DIM}, and the pixel's bit in it, {y % DIM, x % DIM}.
  static size_t tile_word(size_t a) {
    const size_t y = a >> fmt::FB_DIM_BITS, x = a & ((size_t(1) << fmt::FB_DIM_BITS) - 1);
    return ((y >> fmt::CLEAR_TILE_BITS) << fmt::CLEAR_TILE_DIM_BITS) | (x >> fmt::CLEAR_TILE_BITS);
  }
  static int tile_bit(size_t a) {
    const size_t in_tile = (size_t(1) << fmt::CLEAR_TILE_BITS) - 1;
    return int((((a >> fmt::FB_DIM_BITS) & in_tile) << fmt::CLEAR_TILE_BITS) | (a & in_tile));
  }
  bool depth_written(size_t a) const { return (depth_flags[tile_word(a)] >> tile_bit(a)) & 1; }
  bool color_written(size_t a, size_t c) const { return (color_flags[tile_word(a) * CH + c] >> tile_bit(a)) & 1; }
  // What the pixel holds: its memory word, or the clear value if not written since the clear.
  uint32_t depth_at(size_t a) const { return depth_written(a) ? depth[a] : clear_depth; }
  uint32_t color_at(size_t a) const {
    uint32_t v = 0;
    for (size_t c = 0; c < CH; ++c) {
      const uint32_t byte = uint32_t((1u << fmt::COLOR_BITS) - 1) << (c * fmt::COLOR_BITS);
      v |= (color_written(a, c) ? color[a] : clear_color) & byte;
    }
    return v;
  }
  // A write: the memory word, and the pixel's flag with it (a bit-write mask).
  void write_depth(size_t a, uint32_t d) {
    depth[a] = d;
    depth_flags[tile_word(a)] |= uint64_t(1) << tile_bit(a);
  }
  // The channels of mask (bit c: channel c) only, and their flags.
  void write_color(size_t a, uint32_t v, uint64_t mask = (1u << CH) - 1) {
    if (mask == (1u << CH) - 1) {  // every channel: the word and each channel's flag
      color[a] = v;
      for (size_t c = 0; c < CH; ++c) color_flags[tile_word(a) * CH + c] |= uint64_t(1) << tile_bit(a);
      return;
    }
    for (size_t c = 0; c < CH; ++c) {
      if (!((mask >> c) & 1)) continue;
      const uint32_t byte = uint32_t((1u << fmt::COLOR_BITS) - 1) << (c * fmt::COLOR_BITS);
      color[a] = (color[a] & ~byte) | (v & byte);
      color_flags[tile_word(a) * CH + c] |= uint64_t(1) << tile_bit(a);
    }
  }
};

}  // namespace rs
