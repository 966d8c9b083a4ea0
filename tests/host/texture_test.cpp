// Textures on the host (model/host/texture.hpp): the mip pyramid against a
// double-precision box filter of the level above, image files through
// OpenImageIO (a good one read back, and every refusal naming the file),
// the checkerboard and the procedural hook, and the packing of several
// pyramids, a 2048 x 2048 one among them, into texel memory.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "host/texture.hpp"

namespace rs::host {
namespace {

namespace fs = std::filesystem;

uint32_t chan(uint32_t t, int c) { return (t >> (8 * c)) & 0xFFu; }

TexLevel random_level(std::mt19937_64& rng, int w, int h) {
  TexLevel l;
  l.w = w;
  l.h = h;
  l.texels.resize(size_t(w) * size_t(h));
  for (auto& t : l.texels) t = uint32_t(rng());
  return l;
}

// Each level against the mean of its 2 x 2 (or 2 x 1, 1 x 2) texels of the level
// above in double precision, rounded to nearest with ties up.
TEST(Texture, PyramidIsTheRoundedBoxFilter) {
  std::mt19937_64 rng(0x9A);
  for (auto [w, h] : {std::pair{16, 16}, std::pair{32, 4}, std::pair{1, 64}, std::pair{8, 1}, std::pair{1, 1},
                      std::pair{256, 128}}) {
    const Texture t = make_texture(random_level(rng, w, h));
    const int full = int(std::log2(std::max(w, h))) + 1;
    ASSERT_EQ(int(t.levels.size()), full) << w << " x " << h;
    for (size_t k = 1; k < t.levels.size(); ++k) {
      const TexLevel& up = t.levels[k - 1];
      const TexLevel& l = t.levels[k];
      ASSERT_EQ(l.w, std::max(1, w >> k));
      ASSERT_EQ(l.h, std::max(1, h >> k));
      for (int y = 0; y < l.h; ++y)
        for (int x = 0; x < l.w; ++x)
          for (int c = 0; c < 4; ++c) {
            double sum = 0;
            int n = 0;
            for (int j = 0; j < (up.h > 1 ? 2 : 1); ++j)
              for (int i = 0; i < (up.w > 1 ? 2 : 1); ++i, ++n)
                sum += double(chan(up.at((up.w > 1 ? 2 * x : x) + i, (up.h > 1 ? 2 * y : y) + j), c));
            ASSERT_EQ(double(chan(l.at(x, y), c)), std::floor(sum / n + 0.5))
                << w << " x " << h << " level " << k << " (" << x << ", " << y << ") channel " << c;
          }
    }
  }
  // A partial pyramid stops where asked.
  EXPECT_EQ(make_texture(random_level(rng, 64, 64), 3).levels.size(), 3u);
}

class TextureFiles : public ::testing::Test {
 protected:
  fs::path dir_;
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("rs_texture_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write_png(const std::string& name, int w, int h, int ch, const std::vector<uint8_t>& px) {
    const std::string path = (dir_ / name).string();
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
    OIIO::ImageSpec spec(w, h, ch, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    EXPECT_TRUE(out && out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, px.data()) && out->close());
    return path;
  }
  // The message of the TextureError load_texture(path) throws ("" if none).
  static std::string refusal(const std::string& path) {
    try {
      load_texture(path);
    } catch (const TextureError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(TextureFiles, ReadsRgbaAndGrey) {
  std::vector<uint8_t> px;
  for (int i = 0; i < 4 * 2 * 4; ++i) px.push_back(uint8_t(i * 7 + 3));
  const Texture t = load_texture(write_png("rgba.png", 4, 2, 4, px));
  ASSERT_EQ(t.log2_w, 2);
  ASSERT_EQ(t.log2_h, 1);
  for (int i = 0; i < 8; ++i) {
    const uint32_t want = uint32_t(px[size_t(4 * i)]) | uint32_t(px[size_t(4 * i + 1)]) << 8 |
                          uint32_t(px[size_t(4 * i + 2)]) << 16 | uint32_t(px[size_t(4 * i + 3)]) << 24;
    EXPECT_EQ(t.levels[0].texels[size_t(i)], want) << "texel " << i;
  }
  const Texture g = load_texture(write_png("grey.png", 2, 2, 1, {0, 100, 200, 255}));
  EXPECT_EQ(g.levels[0].at(1, 0), 0xFF646464u);
  EXPECT_EQ(g.levels.size(), 2u);
}

TEST_F(TextureFiles, RefusalsNameTheFile) {
  const std::string missing = (dir_ / "missing.png").string();
  EXPECT_NE(refusal(missing).find(missing), std::string::npos) << refusal(missing);
  const std::string garbage = (dir_ / "garbage.png").string();
  std::ofstream(garbage) << "not an image at all";
  EXPECT_NE(refusal(garbage).find(garbage), std::string::npos) << refusal(garbage);
  const std::string npot = write_png("npot.png", 3, 4, 3, std::vector<uint8_t>(36, 9));
  EXPECT_NE(refusal(npot).find(npot), std::string::npos);
  EXPECT_NE(refusal(npot).find("power of two"), std::string::npos) << refusal(npot);
  const int big = 2 << fmt::TEX_LOG2_MAX;
  const std::string large = write_png("large.png", big, 1, 1, std::vector<uint8_t>(size_t(big), 1));
  EXPECT_NE(refusal(large).find(large), std::string::npos);
  EXPECT_NE(refusal(large).find(std::to_string(1 << fmt::TEX_LOG2_MAX)), std::string::npos) << refusal(large);
}

TEST(Texture, CheckerboardAndProceduralHook) {
  const Texture c = procedural_texture(3, 2, checkerboard(2, 0x11u, 0x22u));
  ASSERT_EQ(c.levels[0].w, 8);
  ASSERT_EQ(c.levels[0].h, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(c.levels[0].at(x, y), ((x / 2 + y / 2) % 2) ? 0x22u : 0x11u);
  // The hook gets the level-0 size and its texels become level 0.
  int seen_w = 0, seen_h = 0;
  const Texture p = procedural_texture(1, 4, [&](int w, int h) {
    seen_w = w;
    seen_h = h;
    std::vector<uint32_t> t(size_t(w) * size_t(h));
    for (size_t i = 0; i < t.size(); ++i) t[i] = uint32_t(i);
    return t;
  });
  EXPECT_EQ(seen_w, 2);
  EXPECT_EQ(seen_h, 16);
  EXPECT_EQ(p.levels[0].at(1, 3), 7u);
  EXPECT_THROW(procedural_texture(fmt::TEX_LOG2_MAX + 1, 0, checkerboard(1, 0, 1)), TextureError);
}

// Several pyramids in memory at once, a 2048 x 2048 one first: every texel of
// every level reads back at its place, the pyramids do not overlap, and the
// memory refuses what does not fit.
TEST(Texture, PackingSeveralPyramids) {
  std::mt19937_64 rng(0x9AC);
  std::vector<Texture> tex = {make_texture(random_level(rng, 2048, 2048)), make_texture(random_level(rng, 512, 64)),
                              make_texture(random_level(rng, 1, 2048)), make_texture(random_level(rng, 2048, 1)),
                              make_texture(random_level(rng, 1, 1))};
  EXPECT_EQ(tex[0].bank_words(), 1398102u);  // (4^11 - 1) / 3 + 1
  const TexPacking p = pack_textures(tex);
  TexMemory mem;
  load_textures(mem, p);
  ASSERT_EQ(p.desc.size(), tex.size());
  uint64_t end = 0;
  for (size_t i = 0; i < tex.size(); ++i) {
    EXPECT_EQ(p.desc[i].base, end) << "texture " << i << " right after the one before";
    end += tex[i].bank_words();
    for (size_t k = 0; k < tex[i].levels.size(); ++k) {
      const TexLevel& l = tex[i].levels[k];
      for (int y = 0; y < l.h; y += 1 + l.h / 64)
        for (int x = 0; x < l.w; x += 1 + l.w / 64)
          ASSERT_EQ(mem.texel(mem.desc[i], int(k), uint64_t(x), uint64_t(y)), l.at(x, y))
              << "texture " << i << " level " << k << " (" << x << ", " << y << ")";
    }
  }
  EXPECT_EQ(p.words, end);
  EXPECT_LE(end, TexMemory::BANK_WORDS);
  // No two texels on one word of one bank.
  std::vector<uint8_t> used(TexMemory::BANK_WORDS * TexMemory::BANKS, 0);
  for (const TexWrite& w : p.writes) ASSERT_EQ(used[size_t(w.addr)]++, 0) << "address " << w.addr << " written twice";
  // Two 2048 x 2048 pyramids do not fit; nine textures exceed the table.
  EXPECT_THROW(pack_textures({tex[0], tex[0]}), TextureError);
  EXPECT_THROW(pack_textures(std::vector<Texture>(size_t(fmt::TEX_DESCS) + 1, tex[4])), TextureError);
}

}  // namespace
}  // namespace rs::host
