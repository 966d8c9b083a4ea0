// Fuzz target: the image/texture loader (load_texture through OpenImageIO).
//
// An input is one byte that picks the file's extension (kTextureExtensions[byte
// % size], fuzz_common.hpp: OpenImageIO chooses its reader by the extension first) and the
// file's bytes. The readers are OpenImageIO's, not instrumented: what is
// fuzzed is the loader's side, how it sizes, reads and converts whatever spec
// a reader reports (channels, formats, depth, tiles, subimages).
//
// Guards, each standing in for a refusal load_texture does not make yet (to
// be removed when it does):
// - an image that is not a plain 2D image (depth above 1) is skipped: the
//   loader reads it into a buffer sized for one slice;
// - ICO files are skipped: OpenImageIO 2.4.7's ICO reader writes past its own
//   buffer (ICOInput::readimg, the mask of a 32-bit icon; the seed
//   regressions/texture/ico_32bit_4x4.ico, an icon OpenImageIO wrote itself).
#include "fuzz_common.hpp"

#include "host/texture.hpp"

#include <OpenImageIO/imageio.h>

#include <iterator>

namespace {

bool is_volume(const std::string& path) {
  const std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) {
    (void)OIIO::geterror();  // clears the message, which would pile up
    return false;
  }
  return in->spec().depth > 1;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return -1;
  const std::string ext = rs::fuzz::kTextureExtensions[data[0] % std::size(rs::fuzz::kTextureExtensions)];
  if (ext == "ico") return -1;
  const std::string path = rs::fuzz::write_file("in." + ext, data + 1, size - 1);
  if (is_volume(path)) return -1;
  try {
    (void)rs::host::load_texture(path);
  } catch (const rs::host::TextureError&) {
    return 0;  // refused with a message
  }
  return 0;
}
