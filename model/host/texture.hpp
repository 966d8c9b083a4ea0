// Textures on the host: RGBA8 images (R in bits 7:0) with their mip-map
// pyramids, loaded from files, made procedurally, and packed with their
// descriptors into the sampler's texel memory (model/tex_memory.hpp).
//
// The pyramid's filter: each level from the one above by a 2 x 2 box in the
// stored RGBA8 values, correctly rounded (the sum plus half the count, divided
// by the count: ties up); a level only one of whose sides still halves (a
// rectangular texture's tail) averages 2 x 1 (or 1 x 2). The values are
// averaged as stored: an sRGB-encoded image is treated as linear (no
// decoding), as the sampler filters them.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tex_memory.hpp"

namespace rs::host {

struct TexLevel {
  int w = 1, h = 1;
  std::vector<uint32_t> texels;  // row-major, w x h, RGBA8 with R in bits 7:0
  uint32_t at(int x, int y) const { return texels[size_t(y) * size_t(w) + size_t(x)]; }
};

struct Texture {
  int log2_w = 0, log2_h = 0;
  std::vector<TexLevel> levels;  // level 0 first; sides max(1, side >> k)
  // How it was made, the words of a triangle file's texture line after its
  // index (triangle_file.hpp): "checker LOG2W LOG2H CELL C0 C1" (checker_texture,
  // C0 and C1 as 8 lower-case hex digits) or "file PATH" (load_texture, PATH as
  // given), then " levels=N" if it has fewer levels than the full pyramid.
  // Empty for any other texture: such a texture cannot be written to a file.
  std::string source;
  // The words it takes in each bank of texel memory.
  uint64_t bank_words() const {
    return TexMemory::level_offset(uint64_t(log2_w), uint64_t(log2_h), int(levels.size()));
  }
};

// A file that cannot be a texture: missing, unreadable, not a regular file
// or larger than kImageFileInput allows (host/input_file.hpp), a volume or
// deep image, not a power of two on a side or larger than 2^TEX_LOG2_MAX, or
// not of 1 to 4 channels; the message names the file and why.
struct TextureError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The next level's texels: max(1, w / 2) x max(1, h / 2), the box filter above.
TexLevel box_filter_level(const TexLevel& above);
// A texture of level 0 (w x h, powers of two up to 2^TEX_LOG2_MAX) and `levels`
// levels (0: the full pyramid down to 1 x 1).
Texture make_texture(TexLevel level0, int levels = 0);
// A texture image file through OpenImageIO: 1 to 4 channels (grey, grey and
// alpha, RGB, RGBA) converted to RGBA8, alpha 255 where there is none. Only
// level 0 of the first subimage is read, and only a 2D image (depth 1). A stop
// request (host/stop.hpp) ends the read and throws Interrupted.
Texture load_texture(const std::string& path, int levels = 0);

// A procedural level 0: given its size, returns w x h RGBA8 texels, row-major
// (a reaction-diffusion process, for example).
using TexelGenerator = std::function<std::vector<uint32_t>(int w, int h)>;
Texture procedural_texture(int log2_w, int log2_h, const TexelGenerator& gen, int levels = 0);
// A checkerboard of cell x cell squares, c0 at (0, 0).
TexelGenerator checkerboard(int cell, uint32_t c0, uint32_t c1);
// procedural_texture(log2_w, log2_h, checkerboard(cell, c0, c1), levels) with
// its source set (cell >= 1), so that a triangle file can name it.
Texture checker_texture(int log2_w, int log2_h, int cell, uint32_t c0, uint32_t c1, int levels = 0);

// Textures packed one after the other into texel memory, each pyramid at the
// next free word of the banks, descriptor i for texture i: a TexPacking
// (tex_memory.hpp, with load_textures(), which applies it to a memory image).
using rs::TexPacking;
using rs::TexWrite;
using rs::load_textures;
// Refuses more than TEX_DESCS textures or more than banks of bank_words hold.
TexPacking pack_textures(const std::vector<Texture>& textures, uint64_t first_word = 0,
                         uint64_t bank_words = TexMemory::BANK_WORDS);

}  // namespace rs::host
