// The texel memory of rs_tex_sample as the host loads it and the model reads
// it: TEX_BANKS banks of 2^TEX_BANK_ADDR_BITS RGBA8 words (R in bits 7:0) and
// the descriptor table. The host writes it through the unit's write port
// (write(): the address {bank word, bank}); the bench drives the same writes
// into the RTL, so both hold the same image. What the host loads is a
// TexPacking, its descriptors and port writes (host::pack_textures makes one
// of textures), which load_textures() applies to a memory image.
//
// Texel (x, y) of level k of a texture lives in bank (x & 1) | (y & 1) << 1 at
// word base + level_offset(k) + (y >> 1) 2^max(lw(k) - 1, 0) + (x >> 1), with
// lw(k) = max(log2_w - k, 0): each level takes the same words in every bank
// (rtl/rs_formats.def, rtl/rs_tex_sample.sv).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "rs_formats.hpp"

namespace rs {

struct TexMemory {
  static constexpr size_t BANKS = size_t(fmt::TEX_BANKS);
  static constexpr uint64_t BANK_WORDS = uint64_t(1) << fmt::TEX_BANK_ADDR_BITS;

  std::array<std::vector<uint32_t>, BANKS> bank;
  std::array<fmt::tex_desc_t, fmt::TEX_DESCS> desc{};
  uint64_t words = BANK_WORDS;  // words per bank; fewer (a bench's) take every word modulo it

  explicit TexMemory(int bank_addr_bits = fmt::TEX_BANK_ADDR_BITS) : words(uint64_t(1) << bank_addr_bits) {
    for (auto& b : bank) b.assign(size_t(words), 0u);
  }

  // The write port: address {bank word, bank}.
  void write(uint64_t addr, uint32_t texel) {
    bank[addr & (BANKS - 1)][size_t((addr >> fmt::TEX_BANK_SEL_BITS) & (words - 1))] = texel;
  }

  // log2 of a level's side: max(log2_side - k, 0).
  static int level_log2(uint64_t log2_side, int k) { return std::max(int(log2_side) - k, 0); }
  // The words of one level in each bank.
  static uint64_t level_words(uint64_t lw, uint64_t lh, int k) {
    return uint64_t(1) << (std::max(level_log2(lw, k) - 1, 0) + std::max(level_log2(lh, k) - 1, 0));
  }
  // The words of levels 0 .. k - 1 in each bank (a pyramid of n levels takes level_offset(n)).
  static uint64_t level_offset(uint64_t lw, uint64_t lh, int k) {
    uint64_t off = 0;
    for (int j = 0; j < k; ++j) off += level_words(lw, lh, j);
    return off;
  }
  static size_t bank_of(uint64_t x, uint64_t y) { return size_t((x & 1) | ((y & 1) << 1)); }
  // The word of texel (x, y) (inside level k) in its bank.
  static uint64_t word_of(const fmt::tex_desc_t& d, int k, uint64_t x, uint64_t y) {
    const int row_sh = std::max(level_log2(d.log2_w, k) - 1, 0);
    return (d.base + level_offset(d.log2_w, d.log2_h, k) + ((y >> 1) << row_sh) + (x >> 1)) &
           (BANK_WORDS - 1);
  }
  // The write-port address of texel (x, y) of level k.
  static uint64_t mem_addr(const fmt::tex_desc_t& d, int k, uint64_t x, uint64_t y) {
    return (word_of(d, k, x, y) << fmt::TEX_BANK_SEL_BITS) | bank_of(x, y);
  }
  uint32_t texel(const fmt::tex_desc_t& d, int k, uint64_t x, uint64_t y) const {
    return bank[bank_of(x, y)][size_t(word_of(d, k, x, y) & (words - 1))];
  }
};

// What the host loads into texel memory: the descriptor table's entries and the
// writes its port takes, (address {bank word, bank}, texel); host::pack_textures
// packs textures so, each pyramid at the next free word of the banks,
// descriptor i for texture i.
struct TexWrite {
  uint64_t addr = 0;
  uint32_t texel = 0;
};
struct TexPacking {
  std::vector<fmt::tex_desc_t> desc;  // entry i of the table: texture i
  std::vector<TexWrite> writes;       // every texel of every level
  uint64_t words = 0;                 // words used in each bank
};
// The packing applied to a memory image (descriptors and texels).
inline void load_textures(TexMemory& mem, const TexPacking& p) {
  for (size_t i = 0; i < p.desc.size(); ++i) mem.desc[i] = p.desc[i];
  for (const TexWrite& w : p.writes) mem.write(w.addr, w.texel);
}

}  // namespace rs
