// Textures on the host (texture.hpp): pyramids, files, procedural images and
// the packing into texel memory.
#include "host/texture.hpp"

#include "host/input_file.hpp"
#include "host/stop.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <utility>

namespace rs::host {
namespace {

bool is_pow2(int64_t n) { return n > 0 && (n & (n - 1)) == 0; }
int log2_of(int64_t n) {
  int k = 0;
  while ((int64_t(1) << k) < n) ++k;
  return k;
}

// Texture::source's tail: " levels=N" for a partial pyramid, nothing for the full one.
std::string levels_suffix(const Texture& t) {
  const size_t full = size_t(std::max(t.log2_w, t.log2_h) + 1);
  return t.levels.size() < full ? " levels=" + std::to_string(t.levels.size()) : "";
}

}  // namespace

TexLevel box_filter_level(const TexLevel& above) {
  TexLevel l;
  l.w = std::max(1, above.w / 2);
  l.h = std::max(1, above.h / 2);
  const int fx = above.w > 1 ? 2 : 1, fy = above.h > 1 ? 2 : 1, n = fx * fy;
  l.texels.resize(size_t(l.w) * size_t(l.h));
  for (int y = 0; y < l.h; ++y) {
    for (int x = 0; x < l.w; ++x) {
      uint32_t out = 0;
      for (int c = 0; c < 4; ++c) {
        uint32_t sum = 0;
        for (int j = 0; j < fy; ++j)
          for (int i = 0; i < fx; ++i) sum += (above.at(x * fx + i, y * fy + j) >> (8 * c)) & 0xFFu;
        out |= ((sum + uint32_t(n / 2)) / uint32_t(n)) << (8 * c);  // round to nearest, ties up
      }
      l.texels[size_t(y) * size_t(l.w) + size_t(x)] = out;
    }
  }
  return l;
}

Texture make_texture(TexLevel level0, int levels) {
  if (!is_pow2(level0.w) || !is_pow2(level0.h) || level0.w > (1 << fmt::TEX_LOG2_MAX) ||
      level0.h > (1 << fmt::TEX_LOG2_MAX))
    throw TextureError("texture of " + std::to_string(level0.w) + " x " + std::to_string(level0.h) +
                       ": each side must be a power of two up to " + std::to_string(1 << fmt::TEX_LOG2_MAX));
  if (level0.texels.size() != size_t(level0.w) * size_t(level0.h))
    throw TextureError("texture of " + std::to_string(level0.w) + " x " + std::to_string(level0.h) + " has " +
                       std::to_string(level0.texels.size()) + " texels");
  Texture t;
  t.log2_w = log2_of(level0.w);
  t.log2_h = log2_of(level0.h);
  const int full = std::max(t.log2_w, t.log2_h) + 1;
  if (levels <= 0 || levels > full) levels = full;
  t.levels.push_back(std::move(level0));
  while (int(t.levels.size()) < levels) t.levels.push_back(box_filter_level(t.levels.back()));
  return t;
}

namespace {

// The file extensions a texture may have and the OpenImageIO reader each
// names: only these readers see a texture's bytes. OpenImageIO 2.4's rarer
// readers are not safe on malformed files (found by tests/fuzz, the inputs
// in tests/fuzz/regressions/texture/): its ICO reader writes past its buffer
// on a 32-bit icon, its IFF reader frees what it did not allocate, an
// OpenEXR header makes it allocate gigabytes, its DDS reader overflowed a
// 2D buffer with a volume and does not come back from some 4 x 4 files of
// under 200 bytes. OpenImageIO would otherwise
// hand a file its extension's reader refuses to every reader in turn.
constexpr std::pair<const char*, const char*> kTextureReaders[] = {
    {"png", "png"},   {"jpg", "jpeg"}, {"jpeg", "jpeg"}, {"tif", "tiff"}, {"tiff", "tiff"}, {"tga", "targa"},
    {"bmp", "bmp"},   {"ppm", "pnm"},  {"pgm", "pnm"},   {"pbm", "pnm"},  {"pnm", "pnm"}};
constexpr const char* kTextureExtensionList = ".png, .jpg, .jpeg, .tif, .tiff, .tga, .bmp, .ppm, .pgm, .pbm, .pnm";

// The reader for path's extension (case aside), or nullptr.
const char* texture_reader(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  if (!ext.empty()) ext.erase(0, 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  for (const auto& [e, reader] : kTextureReaders)
    if (ext == e) return reader;
  return nullptr;
}

// A PNG file (by its signature, whatever its name) must hold its chunks
// whole, through IEND: OpenImageIO 2.4's PNG reader leaks the message it
// makes when libpng reads past the end of the file (PNGInput's read
// callback, found by tests/fuzz: regressions/texture/png_truncated_chunk.png).
void check_png_chunks(const std::string& path, const std::string& bytes) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) return;
  auto u32 = [&](size_t at) {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | uint8_t(bytes[at + i]);
    return v;
  };
  for (size_t at = 8; at + 12 <= bytes.size();) {
    const uint64_t end = uint64_t(at) + 12 + u32(at);  // length, type, data, CRC
    if (end > bytes.size()) break;
    if (bytes.compare(at + 4, 4, "IEND") == 0) return;
    at = size_t(end);
  }
  throw TextureError("texture " + path + " is a truncated PNG file (a chunk runs past its end, or no IEND)");
}

}  // namespace

Texture load_texture(const std::string& path, int levels) {
  // A regular file of a bounded size, before OpenImageIO opens it: a FIFO
  // or a device would block it or feed it without end.
  std::string bytes;
  try {
    bytes = InputFile(path, kImageFileInput).read_all();
  } catch (const InputFileError& e) {
    throw TextureError(e.what());
  }
  const char* reader = texture_reader(path);
  if (!reader)
    throw TextureError("texture " + path + ": not a file name rastersim reads as an image (it reads " +
                       kTextureExtensionList + ")");
  check_png_chunks(path, bytes);
  throw_if_interrupted();
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the stored values, not premultiplied ones
  // The extension's reader alone (no fall-back to the others).
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(reader);
  OIIO::ImageSpec opened;
  if (!in || !in->open(path, opened, config)) {
    std::string why = in ? in->geterror() : OIIO::geterror();
    throw TextureError("cannot read texture " + path + ": " + (why.empty() ? "cannot open it" : why));
  }
  // Only what the texture unit takes is read: level 0 of the first
  // subimage, one plane of 1 to 4 channels, power-of-two sides up to
  // 2^TEX_LOG2_MAX. The rest is refused before any pixel buffer exists, so
  // that the buffer below, sized from these checked figures, is the size
  // OpenImageIO writes (a volume's planes, or a fifth channel, would not fit).
  const OIIO::ImageSpec& spec = in->spec();
  const int w = spec.width, h = spec.height, d = spec.depth, ch = spec.nchannels;
  const std::string size = std::to_string(w) + " x " + std::to_string(h);
  if (d != 1)
    throw TextureError("texture " + path + " is a volume of " + size + " x " + std::to_string(d) +
                       " texels: the texture unit takes 2D images only (depth 1)");
  if (spec.deep) throw TextureError("texture " + path + " holds deep data: the texture unit takes flat 2D images");
  if (!is_pow2(w) || !is_pow2(h) || w > (1 << fmt::TEX_LOG2_MAX) || h > (1 << fmt::TEX_LOG2_MAX))
    throw TextureError("texture " + path + " is " + size + ": each side must be a power of two up to " +
                       std::to_string(1 << fmt::TEX_LOG2_MAX));
  if (ch < 1 || ch > 4)
    throw TextureError("texture " + path + " has " + std::to_string(ch) + " channels (1 to 4 are read)");
  // One byte a channel, the strides explicit: pixel, row and plane.
  const OIIO::stride_t xs = ch, ys = OIIO::stride_t(w) * ch, zs = ys * h;
  std::vector<uint8_t> px(static_cast<size_t>(zs));
  // OpenImageIO calls back between the chunks of scanlines or tiles it
  // reads: a stop request ends the read there.
  const auto stop_reading = [](void*, float) { return stop_requested(); };
  const bool read = in->read_image(0, 0, 0, ch, OIIO::TypeDesc::UINT8, px.data(), xs, ys, zs, stop_reading, nullptr);
  throw_if_interrupted();
  if (!read) throw TextureError("cannot read texture " + path + ": " + in->geterror());
  in->close();
  TexLevel l0;
  l0.w = w;
  l0.h = h;
  l0.texels.resize(size_t(w) * size_t(h));
  for (size_t i = 0; i < l0.texels.size(); ++i) {
    const uint8_t* p = &px[i * size_t(ch)];
    uint32_t r = p[0], g = p[0], b = p[0], a = 255;
    if (ch == 2) a = p[1];
    if (ch >= 3) {
      g = p[1];
      b = p[2];
    }
    if (ch == 4) a = p[3];
    l0.texels[i] = r | (g << 8) | (b << 16) | (a << 24);
  }
  Texture t = make_texture(std::move(l0), levels);
  t.source = "file " + path + levels_suffix(t);
  return t;
}

Texture procedural_texture(int log2_w, int log2_h, const TexelGenerator& gen, int levels) {
  if (log2_w < 0 || log2_h < 0 || log2_w > fmt::TEX_LOG2_MAX || log2_h > fmt::TEX_LOG2_MAX)
    throw TextureError("procedural texture of 2^" + std::to_string(log2_w) + " x 2^" + std::to_string(log2_h) +
                       ": sides up to 2^" + std::to_string(fmt::TEX_LOG2_MAX));
  TexLevel l0;
  l0.w = 1 << log2_w;
  l0.h = 1 << log2_h;
  l0.texels = gen(l0.w, l0.h);
  return make_texture(std::move(l0), levels);
}

TexelGenerator checkerboard(int cell, uint32_t c0, uint32_t c1) {
  return [=](int w, int h) {
    std::vector<uint32_t> t(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) t[size_t(y) * size_t(w) + size_t(x)] = ((x / cell + y / cell) & 1) ? c1 : c0;
    return t;
  };
}

Texture checker_texture(int log2_w, int log2_h, int cell, uint32_t c0, uint32_t c1, int levels) {
  if (cell < 1) throw TextureError("checkerboard cell " + std::to_string(cell) + ": at least 1 texel");
  Texture t = procedural_texture(log2_w, log2_h, checkerboard(cell, c0, c1), levels);
  char colours[24];
  std::snprintf(colours, sizeof colours, " %08x %08x", unsigned(c0), unsigned(c1));
  t.source = "checker " + std::to_string(log2_w) + " " + std::to_string(log2_h) + " " + std::to_string(cell) + colours +
             levels_suffix(t);
  return t;
}

TexPacking pack_textures(const std::vector<Texture>& textures, uint64_t first_word, uint64_t bank_words) {
  if (textures.size() > size_t(fmt::TEX_DESCS))
    throw TextureError(std::to_string(textures.size()) + " textures: the descriptor table holds " +
                       std::to_string(fmt::TEX_DESCS));
  TexPacking p;
  uint64_t next = first_word;
  for (const Texture& t : textures) {
    if (next + t.bank_words() > bank_words)
      throw TextureError("textures need more than the " + std::to_string(bank_words) +
                         " words of a texel memory bank");
    fmt::tex_desc_t d;
    d.base = next;
    d.log2_w = uint64_t(t.log2_w);
    d.log2_h = uint64_t(t.log2_h);
    d.levels = uint64_t(t.levels.size());
    for (size_t k = 0; k < t.levels.size(); ++k) {
      const TexLevel& l = t.levels[k];
      for (int y = 0; y < l.h; ++y)
        for (int x = 0; x < l.w; ++x)
          p.writes.push_back({TexMemory::mem_addr(d, int(k), uint64_t(x), uint64_t(y)), l.at(x, y)});
    }
    p.desc.push_back(d);
    next += t.bank_words();
  }
  p.words = next;
  return p;
}

}  // namespace rs::host
