// The frame a render produces, in the form the output writers consume.
// Row 0 is the top of the screen; index = y * width + x.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rs {

struct Frame {
  int width = 0;
  int height = 0;
  std::vector<uint32_t> color;     // RGBA8, R in bits 7:0, A in bits 31:24
  std::vector<uint32_t> depth;     // 24-bit UNORM depth in bits 23:0
  std::vector<uint32_t> ids;       // k + 1 where triangle k of the stream is visible, 0 where none
  std::vector<uint32_t> overdraw;  // fragments the rasterizer generated at the pixel

  Frame() = default;
  Frame(int w, int h)
      : width(w), height(h), color(size_t(w) * h), depth(size_t(w) * h), ids(size_t(w) * h),
        overdraw(size_t(w) * h) {}
  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

}  // namespace rs
