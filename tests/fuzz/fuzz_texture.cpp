// Fuzz target: the image/texture loader (load_texture through OpenImageIO).
//
// An input is one byte that picks the file's extension (kTextureExtensions[byte
// % size], fuzz_common.hpp: OpenImageIO chooses its reader by the extension first) and the
// file's bytes. The readers are OpenImageIO's, not instrumented: what is
// fuzzed is the loader's side, how it sizes, reads and converts whatever spec
// a reader reports (channels, formats, depth, tiles, subimages).
//
// No guard: volumes, deep images and ICO icons (whose OpenImageIO reader
// writes past its buffer: regressions/texture/ico_32bit_4x4.ico) are refused
// by load_texture itself, before a pixel is read.
#include "fuzz_common.hpp"

#include "host/texture.hpp"

#include <iterator>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return -1;
  const std::string ext = rs::fuzz::kTextureExtensions[data[0] % std::size(rs::fuzz::kTextureExtensions)];
  const std::string path = rs::fuzz::write_file("in." + ext, data + 1, size - 1);
  try {
    (void)rs::host::load_texture(path);
  } catch (const rs::host::TextureError&) {
    return 0;  // refused with a message
  }
  return 0;
}
