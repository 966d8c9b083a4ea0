// Image writers: every file is read back with OpenImageIO and compared value
// for value with what was written.
#include "output/images.hpp"

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../test_files.hpp"

namespace rs {
namespace {

using test::lstat_of;
using test::names_in;
using test::read_file;
using test::write_file;

// An image as read back: its spec and its pixels in the requested type.
template <typename T>
struct Read {
  OIIO::ImageSpec spec;
  std::vector<T> pixels;
};

// Reads a whole image as `type`. PNG RGBA is read with straight alpha, as
// written, so the colour bytes are not premultiplied on the way in.
template <typename T>
Read<T> read_image(const std::string& path, OIIO::TypeDesc type) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw std::runtime_error("cannot open " + path + ": " + OIIO::geterror());
  Read<T> r;
  r.spec = in->spec();
  r.pixels.resize(size_t(r.spec.width) * r.spec.height * r.spec.nchannels);
  if (!in->read_image(0, 0, 0, r.spec.nchannels, type, r.pixels.data())) {
    throw std::runtime_error("cannot read " + path + ": " + in->geterror());
  }
  in->close();
  return r;
}

// A 5x3 frame with distinct values everywhere, including extremes, so a
// swapped channel, flipped row or transposed index shows.
Frame test_frame() {
  Frame f(5, 3);
  for (int y = 0; y < f.height; ++y) {
    for (int x = 0; x < f.width; ++x) {
      const size_t i = f.index(x, y);
      const uint32_t r = uint32_t(x * 50), g = uint32_t(y * 100), b = uint32_t(255 - x * 10),
                     a = uint32_t(x == 0 ? 0 : 40 * y + 20 + x);
      f.color[i] = r | g << 8 | b << 16 | a << 24;
      f.depth[i] = uint32_t(i * 1000003u) & 0xFFFFFFu;
      f.ids[i] = uint32_t(i);
      f.overdraw[i] = uint32_t(i % 4);
    }
  }
  f.depth[0] = 0;
  f.depth[1] = 0xFFFFFF;
  f.depth[2] = 0x800000;
  f.depth[3] = 1;
  return f;
}

TEST(Images, ColorPngRoundTripsExactBytes) {
  test::TempDir tmp;
  const Frame f = test_frame();
  const std::string path = tmp.file("color.png");
  write_color_png(path, f);

  const auto r = read_image<uint8_t>(path, OIIO::TypeDesc::UINT8);
  ASSERT_EQ(r.spec.width, f.width);
  ASSERT_EQ(r.spec.height, f.height);
  ASSERT_EQ(r.spec.nchannels, 4);
  EXPECT_EQ(r.spec.format, OIIO::TypeDesc::UINT8);
  for (size_t i = 0; i < f.color.size(); ++i) {
    for (int ch = 0; ch < 4; ++ch) {
      // Zero alpha and partial alpha included: nothing is premultiplied.
      ASSERT_EQ(r.pixels[i * 4 + ch], (f.color[i] >> (8 * ch)) & 0xFF) << "pixel " << i << " ch " << ch;
    }
  }
}

TEST(Images, DepthTiffRoundTripsExactFloats) {
  test::TempDir tmp;
  Frame f = test_frame();
  f.depth[4] = 0xAB123456;  // bits 31:24 are not depth and must be ignored
  const std::string path = tmp.file("depth.tif");
  write_depth(path, f);

  const auto r = read_image<float>(path, OIIO::TypeDesc::FLOAT);
  ASSERT_EQ(r.spec.width, f.width);
  ASSERT_EQ(r.spec.height, f.height);
  ASSERT_EQ(r.spec.nchannels, 1);
  EXPECT_EQ(r.spec.format, OIIO::TypeDesc::FLOAT);
  for (size_t i = 0; i < f.depth.size(); ++i) {
    ASSERT_EQ(r.pixels[i], float(double(f.depth[i] & 0xFFFFFF) / 16777215.0)) << "pixel " << i;
  }
  EXPECT_EQ(r.pixels[0], 0.0f);
  EXPECT_EQ(r.pixels[1], 1.0f);
  EXPECT_EQ(r.pixels[4], depth_to_float(0x123456));
}

TEST(Images, DepthToFloatEndsAndMonotonic) {
  EXPECT_EQ(depth_to_float(0), 0.0f);
  EXPECT_EQ(depth_to_float(0xFFFFFF), 1.0f);
  EXPECT_EQ(depth_to_float(0xFF000000), 0.0f);
  // Floats have 24 bits of mantissa, so neighbouring depths stay distinct.
  EXPECT_LT(depth_to_float(0xFFFFFE), depth_to_float(0xFFFFFF));
  EXPECT_LT(depth_to_float(0), depth_to_float(1));
}

TEST(Images, U32TiffRoundTripsExactValues) {
  test::TempDir tmp;
  const int w = 4, h = 3;
  std::vector<uint32_t> v(size_t(w) * h);
  for (size_t i = 0; i < v.size(); ++i) v[i] = uint32_t(i * 0x01010101u);
  v[0] = 0;
  v[1] = 0xFFFFFFF0u;
  v[2] = 0xFFFFFFFFu;
  v[3] = 0x80000001u;
  v[11] = 16777217u;  // not representable as float: catches a float detour
  const std::string path = tmp.file("ids.tif");
  write_u32_image(path, w, h, v);

  const auto r = read_image<uint32_t>(path, OIIO::TypeDesc::UINT32);
  ASSERT_EQ(r.spec.width, w);
  ASSERT_EQ(r.spec.height, h);
  ASSERT_EQ(r.spec.nchannels, 1);
  EXPECT_EQ(r.spec.format, OIIO::TypeDesc::UINT32);
  EXPECT_EQ(r.pixels, v);
}

TEST(Images, U32IsTiffWhateverTheExtension) {
  test::TempDir tmp;
  const std::vector<uint32_t> v = {0xFFFFFFF0u, 7};
  const std::string path = tmp.file("ids.png");
  write_u32_image(path, 2, 1, v);
  const auto r = read_image<uint32_t>(path, OIIO::TypeDesc::UINT32);
  EXPECT_EQ(r.pixels, v);
}

TEST(Images, HeatmapOfAllZeroIsBlack) {
  test::TempDir tmp;
  const std::string path = tmp.file("overdraw.png");
  write_heatmap_png(path, 6, 4, std::vector<uint32_t>(24, 0));
  const auto r = read_image<uint8_t>(path, OIIO::TypeDesc::UINT8);
  ASSERT_EQ(r.spec.width, 6);
  ASSERT_EQ(r.spec.height, 4);
  ASSERT_EQ(r.spec.nchannels, 3);
  for (uint8_t b : r.pixels) ASSERT_EQ(b, 0);
}

TEST(Images, HeatmapScalesToTheMaximum) {
  test::TempDir tmp;
  const std::vector<uint32_t> v = {0, 1, 2, 3, 4, 8};
  const std::string path = tmp.file("overdraw.png");
  write_heatmap_png(path, 3, 2, v);
  const auto r = read_image<uint8_t>(path, OIIO::TypeDesc::UINT8);
  for (size_t i = 0; i < v.size(); ++i) {
    const Rgb8 want = heat_color(v[i], 8);
    for (int ch = 0; ch < 3; ++ch) ASSERT_EQ(r.pixels[i * 3 + ch], want[ch]) << "pixel " << i;
  }
  EXPECT_EQ(heat_color(8, 8), (Rgb8{252, 255, 164}));  // top of the map
}

TEST(Images, HeatColorIsBlackOnlyForZeroAndBrightensMonotonically) {
  EXPECT_EQ(heat_color(0, 100), (Rgb8{0, 0, 0}));
  EXPECT_EQ(heat_color(0, 0), (Rgb8{0, 0, 0}));
  auto luma = [](Rgb8 c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; };
  // The smallest non-zero value on a huge scale is still visibly not black.
  const Rgb8 low = heat_color(1, 1000000);
  EXPECT_GE(int(low[0]) + low[1] + low[2], 60);
  double prev = luma(heat_color(0, 255));
  for (uint32_t v = 1; v <= 255; ++v) {
    const double l = luma(heat_color(v, 255));
    EXPECT_GE(l, prev) << v;
    prev = l;
  }
  EXPECT_EQ(heat_color(500, 255), heat_color(255, 255));  // clamps
  EXPECT_EQ(heat_color(3, 0), heat_color(1, 1));          // no division by zero
}

TEST(Images, HeatmapColorBarIsBelowTheImage) {
  test::TempDir tmp;
  const std::string path = tmp.file("overdraw.png");
  write_heatmap_png(path, 8, 2, std::vector<uint32_t>(16, 0), true);
  const auto r = read_image<uint8_t>(path, OIIO::TypeDesc::UINT8);
  ASSERT_EQ(r.spec.width, 8);
  ASSERT_GT(r.spec.height, 3);  // image, separator row, bar
  auto px = [&](int x, int y, int ch) { return r.pixels[(size_t(y) * 8 + x) * 3 + ch]; };
  for (int x = 0; x < 8; ++x) {
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_EQ(px(x, 0, ch), 0);
      EXPECT_EQ(px(x, 2, ch), 0);  // separator
    }
  }
  const int bar = r.spec.height - 1;
  EXPECT_EQ(px(0, bar, 0) + px(0, bar, 1) + px(0, bar, 2), 0);  // bar starts at zero: black
  EXPECT_EQ(px(7, bar, 0), 252);                                // and ends at the top
  EXPECT_EQ(px(7, bar, 1), 255);
  EXPECT_EQ(px(7, bar, 2), 164);
}

TEST(Diff, IdenticalFrames) {
  const Frame f = test_frame();
  const DiffSummary s = diff_frames(f, f);
  EXPECT_TRUE(s.identical());
  EXPECT_EQ(s.differing_pixels, 0u);
  EXPECT_EQ(s.first_x, -1);
  EXPECT_EQ(s.first_y, -1);
  EXPECT_EQ(s.max_channel_diff, 0u);
  EXPECT_EQ(s.max_depth_diff, 0u);
}

TEST(Diff, FindsFirstDifferingPixelInRasterOrder) {
  const Frame a = test_frame();
  Frame b = a;
  // (1, 2) is further left but on a later row than (3, 1): raster order
  // puts (3, 1) first.
  b.color[b.index(1, 2)] ^= 0x00000080u;
  b.ids[b.index(3, 1)] = 0xFFFFFFF0u;
  b.depth[b.index(4, 2)] += 5;
  const DiffSummary s = diff_frames(a, b);
  EXPECT_EQ(s.differing_pixels, 3u);
  EXPECT_EQ(s.color_differing, 1u);
  EXPECT_EQ(s.id_differing, 1u);
  EXPECT_EQ(s.depth_differing, 1u);
  EXPECT_EQ(s.first_x, 3);
  EXPECT_EQ(s.first_y, 1);
  EXPECT_EQ(s.first_id_a, a.ids[a.index(3, 1)]);
  EXPECT_EQ(s.first_id_b, 0xFFFFFFF0u);
  EXPECT_EQ(s.first_color_a, s.first_color_b);
  EXPECT_EQ(s.max_channel_diff, 0x80u);
  EXPECT_EQ(s.max_depth_diff, 5u);
}

TEST(Diff, MaxChannelDiffIsPerChannelNotPerWord) {
  Frame a(2, 1), b(2, 1);
  a.color[0] = 0x00000100u;  // G = 1
  b.color[0] = 0x000000FFu;  // R = 255: the words differ by 1, R by 255
  a.color[1] = 0x10000000u;
  b.color[1] = 0x30000000u;  // A differs by 0x20
  const DiffSummary s = diff_frames(a, b);
  EXPECT_EQ(s.max_channel_diff, 255u);
  EXPECT_EQ(pixel_diff_heat(a, b, 1), 0x20u);
}

TEST(Diff, DepthAndIdOnlyDifferencesHaveHeat) {
  Frame a(3, 1), b(3, 1);
  b.depth[0] = 1;        // one LSB of 24-bit depth
  b.ids[1] = 1;          // another triangle, same colour
  b.depth[2] = 0x7F0000; // a large depth difference
  EXPECT_GE(pixel_diff_heat(a, b, 0), 1u);
  EXPECT_EQ(pixel_diff_heat(a, b, 1), 255u);
  EXPECT_EQ(pixel_diff_heat(a, b, 2), 0x7Fu);
  b.depth[0] = 0xFF000000u;  // only non-depth bits: no difference
  EXPECT_EQ(pixel_diff_heat(a, b, 0), 0u);
}

TEST(Diff, HeatmapShowsEveryDifferenceAndNothingElse) {
  test::TempDir tmp;
  const Frame a = test_frame();
  Frame b = a;
  b.depth[b.index(0, 0)] ^= 1;
  b.ids[b.index(2, 1)] += 1;
  b.color[b.index(4, 2)] ^= 0x01000000u;  // alpha differs by one
  const std::string path = tmp.file("diff.png");
  const DiffSummary s = write_diff_heatmap_png(path, a, b);
  EXPECT_EQ(s.differing_pixels, 3u);
  EXPECT_EQ(s.first_x, 0);
  EXPECT_EQ(s.first_y, 0);

  const auto r = read_image<uint8_t>(path, OIIO::TypeDesc::UINT8);
  ASSERT_EQ(r.spec.width, a.width);
  ASSERT_EQ(r.spec.height, a.height);
  ASSERT_EQ(r.spec.nchannels, 3);
  for (size_t i = 0; i < a.color.size(); ++i) {
    const Rgb8 want = heat_color(pixel_diff_heat(a, b, i), 255);
    const bool differs = i == a.index(0, 0) || i == a.index(2, 1) || i == a.index(4, 2);
    const int sum = r.pixels[i * 3] + r.pixels[i * 3 + 1] + r.pixels[i * 3 + 2];
    EXPECT_EQ(sum != 0, differs) << "pixel " << i;
    for (int ch = 0; ch < 3; ++ch) EXPECT_EQ(r.pixels[i * 3 + ch], want[ch]) << "pixel " << i;
  }
}

TEST(Diff, SizeMismatchThrows) {
  EXPECT_THROW(diff_frames(Frame(2, 2), Frame(2, 3)), std::runtime_error);
  Frame bad(2, 2);
  bad.ids.pop_back();
  EXPECT_THROW(diff_frames(bad, Frame(2, 2)), std::runtime_error);
}

// Every writer reports the path it could not write and OpenImageIO's reason.
TEST(Images, WriteFailuresNameThePath) {
  test::TempDir tmp;
  const std::string dir = tmp.file("missing");
  const Frame f = test_frame();
  // The missing directory is reported as such, not just as "could not open".
  const char* kMissing = "No such file or directory";
  auto expect_fails = [](const std::string& path, auto&& write, const char* reason = nullptr) {
    try {
      write(path);
      ADD_FAILURE() << "writing " << path << " succeeded";
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      EXPECT_GT(msg.size(), path.size() + 16) << "no reason given: " << msg;
      if (reason) {
        EXPECT_NE(msg.find(reason), std::string::npos) << msg;
      }
    }
  };
  expect_fails(dir + "/color.png", [&](const std::string& p) { write_color_png(p, f); },
               kMissing);
  expect_fails(dir + "/depth.tif", [&](const std::string& p) { write_depth(p, f); },
               kMissing);
  expect_fails(dir + "/ids.tif", [&](const std::string& p) { write_u32_image(p, f.width, f.height, f.ids); },
               kMissing);
  expect_fails(dir + "/od.png", [&](const std::string& p) { write_heatmap_png(p, f.width, f.height, f.overdraw); },
               kMissing);
  expect_fails(dir + "/diff.png", [&](const std::string& p) { write_diff_heatmap_png(p, f, f); },
               kMissing);
  // Inconsistent inputs are refused before anything is written.
  expect_fails(tmp.file("short.tif"), [&](const std::string& p) { write_u32_image(p, 4, 4, f.ids); });
  expect_fails(tmp.file("empty.png"), [&](const std::string& p) { write_color_png(p, Frame()); });
  EXPECT_FALSE(std::filesystem::exists(tmp.file("short.tif")));
}

}  // namespace
}  // namespace rs
