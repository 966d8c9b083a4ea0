// The host's stream made the hardware's input: a float clip-space ClipStream
// (host/clip_stream.hpp) into rtl/rs_core.sv's fixed-point beats, its draws'
// host state into state tokens, its textures into texel memory's packing, and
// the frame state of its viewport. What the model (rs_core.hpp, ModelCore)
// and the RTL harness (sim/core_sim.hpp, CoreSim) both take.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "host/clip_stream.hpp"
#include "host/texture.hpp"
#include "rs_formats.hpp"

namespace rs {

// A stream that cannot be given to the hardware (names the triangle and why).
struct InputRangeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The frame state of a stream: viewport and clear values.
fmt::cfg_t make_cfg(const ClipStream& s);
// A draw's state token: the host state of draw_id, its attributes resolved
// against the build's attribute table; a draw that textures gets the rows
// U, V, RHW as well, and the sides of its texture (one of textures).
// Throws InputRangeError for a texture the stream does not have or an LOD
// value outside 8.8. A value no unit reads is sent as its default (the depth
// function of a draw without the test, kd where the base colour is kd), so a
// token depends on what the draw does alone.
fmt::draw_state_t to_draw_state(const DrawState& s, uint64_t draw_id,
                                const std::vector<std::shared_ptr<const host::Texture>>& textures = {});
// The stream's textures packed into texel memory (host::pack_textures):
// what CoreSim::load_textures and ModelCore::load_textures take. Empty
// without textures; InputRangeError if they do not fit.
host::TexPacking texture_packing(const ClipStream& s);
// The rows of the attribute table the host state uses, a bit per row.
uint64_t attr_rows(const DrawState& s);

// A texture coordinate u as a texture coordinate row's vertex value: u + 16 in
// unsigned 5.19 (TEX_COORD_BIAS + u 2^TEX_COORD_FRAC_BITS rounded to nearest),
// saturated to [0, 2^TEXCOORD_BITS - 1], i.e. u clamped to [-16, 16 - 2^-19].
uint64_t texcoord_to_vertex(double u);

// Clip space to the CLIP_FRAC_BITS fixed point of clip_tri_t, exactly rounded
// to the nearest step (ties up). Every SrcVertex row k of the attribute table
// gets its group's value at component ATTR_COMP[k] (colour rgba, texture
// coordinate uv, normal, light and view directions biased to (n + 1) / 2, generic), clamped to [0, 1] and
// rounded to nearest in its vertex format (1.0 = (2^out_bits - 1) 2^vtx_frac:
// colours 8.16); texture coordinates instead by texcoord_to_vertex() (u in
// [-16, 16)); SrcViewport rows get 0. Throws InputRangeError naming
// the triangle for NaN or Inf, or a coordinate outside the accepted clip-space
// range (-CLIP_INPUT_LIMIT, CLIP_INPUT_LIMIT) once rounded; everything else, vertices behind
// the eye included, is the clipper's.
// The stream is the hardware's input: each draw (ClipStream::draw_list())
// as its state token (draw_id = its index), then its triangles; tri_id is
// the triangle's index in the whole stream.
inline constexpr double CLIP_INPUT_LIMIT = double(int64_t(1) << (fmt::CLIP_BITS - 2 - fmt::CLIP_FRAC_BITS));
std::vector<fmt::clip_beat_t> to_hardware(const ClipStream& s, const fmt::cfg_t& cfg);

}  // namespace rs
