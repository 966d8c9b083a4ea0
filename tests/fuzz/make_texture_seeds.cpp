// Writes fuzz_texture's seeds (corpus/texture/): tiny images in every format
// of kTextureExtensions that OpenImageIO can write, each file prefixed by the
// byte that picks its extension. Built on demand only (target
// make_texture_seeds; run it with the corpus folder as its argument).
#include "fuzz_common.hpp"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <iterator>
#include <vector>

namespace {

struct Image {
  const char* name;
  int w, h, channels;
  OIIO::TypeDesc type;
};

// Power-of-two sides (loaded) and others (refused), 1 to 4 channels, 8 and
// 16 bits and float.
constexpr Image kImages[] = {
    {"rgb4x4", 4, 4, 3, OIIO::TypeDesc::UINT8},    {"grey_alpha2x2", 2, 2, 2, OIIO::TypeDesc::UINT8},
    {"rgba8x1", 8, 1, 4, OIIO::TypeDesc::UINT8},   {"grey3x3", 3, 3, 1, OIIO::TypeDesc::UINT8},
    {"rgb16_2x4", 2, 4, 3, OIIO::TypeDesc::UINT16}, {"rgbafloat2x2", 2, 2, 4, OIIO::TypeDesc::FLOAT},
};

bool write_seed(const std::string& dir, size_t ext_index, const Image& im) {
  const std::string ext = rs::fuzz::kTextureExtensions[ext_index];
  const std::string tmp = (rs::fuzz::work_dir() / ("seed." + ext)).string();
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tmp);
  if (!out) {
    (void)OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(im.w, im.h, im.channels, im.type);
  if (!out->supports("alpha") && (im.channels == 2 || im.channels == 4)) return false;
  if (ext == "dpx" && im.channels == 2) return false;  // OpenImageIO's DPX writer asserts on it
  if (!out->open(tmp, spec)) return false;
  std::vector<float> px(size_t(im.w) * size_t(im.h) * size_t(im.channels));
  for (size_t i = 0; i < px.size(); ++i) px[i] = float((i * 37) % 256) / 255.0f;
  if (!out->write_image(OIIO::TypeDesc::FLOAT, px.data()) || !out->close()) return false;
  std::ifstream in(tmp, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  std::ofstream seed(dir + "/" + im.name + "." + ext, std::ios::binary);
  seed.put(char(ext_index));
  seed << bytes;
  return bool(seed);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_texture_seeds FOLDER\n");
    return 2;
  }
  int n = 0;
  for (size_t e = 0; e < std::size(rs::fuzz::kTextureExtensions); ++e)
    for (const Image& im : kImages) n += write_seed(argv[1], e, im);
  std::printf("%d seeds written\n", n);
  return 0;
}
