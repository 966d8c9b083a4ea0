#include "output/images.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include <OpenImageIO/imageio.h>

namespace rs {

namespace {

constexpr uint32_t kDepthMask = 0xFFFFFFu;
constexpr double kDepthMax = 16777215.0;  // 2^24 - 1

// Number of pixels in a w x h image, rejecting sizes no image file can have
// (OpenImageIO cannot write an empty PNG or TIFF).
size_t pixel_count(const std::string& path, int w, int h) {
  if (w <= 0 || h <= 0) {
    throw std::runtime_error("cannot write " + path + ": bad image size " + std::to_string(w) + "x" +
                             std::to_string(h));
  }
  return size_t(w) * size_t(h);
}

// A plane that does not match its image size would make us read past the end
// of the vector, so it is checked before any pixel is touched.
void check_plane(const std::string& path, const char* plane, size_t have, size_t want) {
  if (have != want) {
    throw std::runtime_error("cannot write " + path + ": " + plane + " has " + std::to_string(have) +
                             " values, expected " + std::to_string(want));
  }
}

// Writes one image with OpenImageIO. `format` names the plugin ("png",
// "tiff") so the file type follows what the data needs, not the extension
// the caller happened to choose: a uint32 image saved through the PNG
// plugin would silently lose precision.
void write_image(const std::string& path, const char* format, const OIIO::ImageSpec& spec,
                 const void* pixels) {
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
  if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
  // OpenImageIO's open error says only "Could not open"; the errno left by
  // the failed open(2) says why (missing directory, permissions, full disk).
  errno = 0;
  if (!out->open(path, spec)) {
    const int err = errno;
    std::string msg = "cannot write " + path + ": " + out->geterror();
    if (err != 0) msg += " (" + std::error_code(err, std::generic_category()).message() + ")";
    throw std::runtime_error(msg);
  }
  const bool wrote = out->write_image(spec.format, pixels);
  std::string error = wrote ? std::string() : out->geterror();
  if (!out->close() && error.empty()) error = out->geterror();
  if (!error.empty()) {
    // Do not leave a truncated image that looks like a valid result.
    std::remove(path.c_str());
    throw std::runtime_error("cannot write " + path + ": " + error);
  }
}

// Control points of the heat colour map, evenly spaced over t in [0, 1]:
// our own coarse approximation of matplotlib's 'inferno', which stays
// perceptually ordered and readable in greyscale and for most colour-blind
// viewers. Eleven points are plenty for a map read by eye.
constexpr std::array<Rgb8, 11> kInferno = {{
    {0, 0, 4},
    {22, 11, 57},
    {66, 10, 104},
    {106, 23, 110},
    {147, 38, 103},
    {188, 55, 84},
    {221, 81, 58},
    {243, 120, 25},
    {252, 165, 10},
    {246, 215, 70},
    {252, 255, 164},
}};

// Where on the map the smallest non-zero value lands. The bottom of inferno
// is almost black; starting non-zero values 15% up keeps them visibly
// purple next to true-black zeros.
constexpr double kLowestNonZero = 0.15;

Rgb8 colormap(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double pos = t * double(kInferno.size() - 1);
  const size_t i = std::min(size_t(pos), kInferno.size() - 2);
  const double f = pos - double(i);
  Rgb8 c;
  for (size_t ch = 0; ch < 3; ++ch) {
    const double v = double(kInferno[i][ch]) * (1.0 - f) + double(kInferno[i + 1][ch]) * f;
    c[ch] = uint8_t(std::lround(v));
  }
  return c;
}

// Heat values mapped against a fixed top `max_value`, with an optional
// colour-bar strip, written as RGB8 PNG.
void write_heat(const std::string& path, int w, int h, const std::vector<uint32_t>& values,
                uint32_t max_value, bool color_bar) {
  const size_t n = pixel_count(path, w, h);
  check_plane(path, "heat map", values.size(), n);

  // A strip about 1/16 of the image tall, but at least a few rows so it is
  // visible on small frames, separated from the image by one black row.
  const int bar_rows = color_bar ? std::max(4, h / 16) : 0;
  const int total_h = color_bar ? h + 1 + bar_rows : h;

  std::vector<uint8_t> rgb(size_t(w) * size_t(total_h) * 3, 0);
  for (size_t i = 0; i < n; ++i) {
    const Rgb8 c = heat_color(values[i], max_value);
    std::copy(c.begin(), c.end(), rgb.begin() + ptrdiff_t(i * 3));
  }
  if (color_bar) {
    for (int x = 0; x < w; ++x) {
      // Column x shows value x on a scale of 0..w-1: black at the left, the
      // top of the map at the right.
      const Rgb8 c = heat_color(uint32_t(x), uint32_t(w - 1));
      for (int y = h + 1; y < total_h; ++y) {
        std::copy(c.begin(), c.end(), rgb.begin() + ptrdiff_t((size_t(y) * size_t(w) + size_t(x)) * 3));
      }
    }
  }
  write_image(path, "png", OIIO::ImageSpec(w, total_h, 3, OIIO::TypeDesc::UINT8), rgb.data());
}

void check_frame_plane(const char* what, const Frame& f, const char* plane, size_t size) {
  const size_t want = size_t(std::max(f.width, 0)) * size_t(std::max(f.height, 0));
  if (size != want) {
    throw std::runtime_error(std::string(what) + ": frame " + plane + " has " + std::to_string(size) +
                             " values, expected " + std::to_string(want));
  }
}

uint32_t abs_diff(uint32_t a, uint32_t b) { return a > b ? a - b : b - a; }

uint32_t max_channel_diff(uint32_t a, uint32_t b) {
  uint32_t m = 0;
  for (int shift = 0; shift < 32; shift += 8) {
    m = std::max(m, abs_diff((a >> shift) & 0xFFu, (b >> shift) & 0xFFu));
  }
  return m;
}

}  // namespace

void write_color_png(const std::string& path, const Frame& frame) {
  const size_t n = pixel_count(path, frame.width, frame.height);
  check_plane(path, "color", frame.color.size(), n);

  // Unpacked by shifts rather than reinterpreted as bytes, so the file is
  // right whatever the host byte order.
  std::vector<uint8_t> rgba(n * 4);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t c = frame.color[i];
    rgba[i * 4 + 0] = uint8_t(c);
    rgba[i * 4 + 1] = uint8_t(c >> 8);
    rgba[i * 4 + 2] = uint8_t(c >> 16);
    rgba[i * 4 + 3] = uint8_t(c >> 24);
  }
  OIIO::ImageSpec spec(frame.width, frame.height, 4, OIIO::TypeDesc::UINT8);
  // OpenImageIO treats RGBA data as premultiplied and would divide colour by
  // alpha when writing PNG (which stores straight alpha). Our bytes are
  // the framebuffer's, to be stored as they are.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  write_image(path, "png", spec, rgba.data());
}

float depth_to_float(uint32_t depth24) {
  // Divide in double, round once to float: the nearest float to the exact
  // quotient, which a reader can reproduce.
  return float(double(depth24 & kDepthMask) / kDepthMax);
}

void write_depth(const std::string& path, const Frame& frame) {
  const size_t n = pixel_count(path, frame.width, frame.height);
  check_plane(path, "depth", frame.depth.size(), n);

  std::vector<float> z(n);
  std::transform(frame.depth.begin(), frame.depth.end(), z.begin(), depth_to_float);
  OIIO::ImageSpec spec(frame.width, frame.height, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Z"};
  spec.attribute("compression", "zip");
  write_image(path, "tiff", spec, z.data());
}

void write_u32_image(const std::string& path, int w, int h, const std::vector<uint32_t>& values) {
  const size_t n = pixel_count(path, w, h);
  check_plane(path, "image", values.size(), n);

  OIIO::ImageSpec spec(w, h, 1, OIIO::TypeDesc::UINT32);
  spec.attribute("compression", "zip");
  write_image(path, "tiff", spec, values.data());
}

Rgb8 heat_color(uint32_t value, uint32_t max_value) {
  if (value == 0) return {0, 0, 0};
  // max_value == 0 with a non-zero value is a caller's inconsistency; treat
  // the value as the maximum rather than dividing by zero.
  const double frac = max_value == 0 ? 1.0 : std::min(1.0, double(value) / double(max_value));
  return colormap(kLowestNonZero + (1.0 - kLowestNonZero) * frac);
}

void write_heatmap_png(const std::string& path, int w, int h, const std::vector<uint32_t>& values,
                       bool color_bar) {
  const uint32_t max_value = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
  write_heat(path, w, h, values, max_value, color_bar);
}

uint32_t pixel_diff_heat(const Frame& a, const Frame& b, size_t i) {
  if (a.ids[i] != b.ids[i]) return 255;
  uint32_t heat = max_channel_diff(a.color[i], b.color[i]);
  const uint32_t dz = abs_diff(a.depth[i] & kDepthMask, b.depth[i] & kDepthMask);
  // The top 8 of the 24 bits; a difference in the low 16 bits alone would
  // scale to 0 and vanish, so any difference counts at least 1.
  if (dz != 0) heat = std::max(heat, std::max(dz >> 16, 1u));
  return heat;
}

DiffSummary diff_frames(const Frame& a, const Frame& b) {
  if (a.width != b.width || a.height != b.height) {
    throw std::runtime_error("diff_frames: frames differ in size, " + std::to_string(a.width) + "x" +
                             std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                             std::to_string(b.height));
  }
  for (const Frame* f : {&a, &b}) {
    check_frame_plane("diff_frames", *f, "color", f->color.size());
    check_frame_plane("diff_frames", *f, "depth", f->depth.size());
    check_frame_plane("diff_frames", *f, "ids", f->ids.size());
  }

  DiffSummary s;
  s.width = a.width;
  s.height = a.height;
  const size_t n = a.color.size();
  for (size_t i = 0; i < n; ++i) {
    const bool color_diff = a.color[i] != b.color[i];
    const uint32_t dz = abs_diff(a.depth[i] & kDepthMask, b.depth[i] & kDepthMask);
    const bool id_diff = a.ids[i] != b.ids[i];
    if (!color_diff && dz == 0 && !id_diff) continue;

    // Index order is raster order (row 0 first), so the first hit is the
    // first differing pixel.
    if (s.differing_pixels == 0) {
      s.first_x = int(i % size_t(a.width));
      s.first_y = int(i / size_t(a.width));
      s.first_color_a = a.color[i];
      s.first_color_b = b.color[i];
      s.first_depth_a = a.depth[i] & kDepthMask;
      s.first_depth_b = b.depth[i] & kDepthMask;
      s.first_id_a = a.ids[i];
      s.first_id_b = b.ids[i];
    }
    ++s.differing_pixels;
    s.color_differing += color_diff;
    s.depth_differing += dz != 0;
    s.id_differing += id_diff;
    s.max_channel_diff = std::max(s.max_channel_diff, max_channel_diff(a.color[i], b.color[i]));
    s.max_depth_diff = std::max(s.max_depth_diff, dz);
  }
  return s;
}

DiffSummary write_diff_heatmap_png(const std::string& path, const Frame& a, const Frame& b) {
  const DiffSummary s = diff_frames(a, b);  // validates sizes before indexing
  std::vector<uint32_t> heat(a.color.size());
  for (size_t i = 0; i < heat.size(); ++i) heat[i] = pixel_diff_heat(a, b, i);
  write_heat(path, a.width, a.height, heat, 255, false);
  return s;
}

void write_animation_gif(const std::string& path, const std::vector<Frame>& frames, int fps) {
  if (frames.empty()) throw std::runtime_error("cannot write " + path + ": no frames");
  const int w = frames.front().width, h = frames.front().height;
  const size_t n = pixel_count(path, w, h);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("gif");
  if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
  if (!out->supports("multiimage"))
    throw std::runtime_error("cannot write " + path + ": this OpenImageIO's GIF writer writes one image only");
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
  const int rate[2] = {std::max(fps, 1), 1};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
  spec.attribute("oiio:LoopCount", 0);  // for ever
  std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
  std::string error;
  errno = 0;
  if (!out->open(path, int(specs.size()), specs.data())) {
    const int err = errno;
    error = "cannot write " + path + ": " + out->geterror();
    if (err != 0) error += " (" + std::error_code(err, std::generic_category()).message() + ")";
    throw std::runtime_error(error);
  }
  std::vector<uint8_t> rgb(3 * n);
  for (size_t k = 0; k < frames.size() && error.empty(); ++k) {
    const Frame& f = frames[k];
    if (f.width != w || f.height != h) {
      error = "frame " + std::to_string(k) + " is " + std::to_string(f.width) + "x" + std::to_string(f.height) +
              ", not " + std::to_string(w) + "x" + std::to_string(h);
      break;
    }
    check_plane(path, "colour", f.color.size(), n);
    for (size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) rgb[3 * i + size_t(c)] = uint8_t((f.color[i] >> (8 * c)) & 0xFFu);
    if (k > 0 && !out->open(path, spec, OIIO::ImageOutput::AppendSubimage)) error = out->geterror();
    else if (!out->write_image(OIIO::TypeDesc::UINT8, rgb.data())) error = out->geterror();
  }
  if (!out->close() && error.empty()) error = out->geterror();
  if (!error.empty()) {
    std::remove(path.c_str());
    throw std::runtime_error("cannot write " + path + ": " + error);
  }
}

}  // namespace rs
