// Model of rtl/rs_depth.sv: the depth test of a fragment against the depth
// buffer (the clear value where the pixel was not written since the clear),
// and the depth write of a passing fragment.
#include "rs_depth.hpp"

namespace rs {

// As rs_depth.sv refuses at elaboration.
static_assert(fmt::ATTR_GROUP[fmt::ATTR_Z] == fmt::attr_group_e::AttrDepth && fmt::ATTR_OUT_BITS[fmt::ATTR_Z] == fmt::DEPTH_BITS,
              "ATTR_Z is the depth row, DEPTH_BITS out");

bool rs_depth_compare(fmt::depth_func_e f, uint32_t z, uint32_t s) {
  using enum fmt::depth_func_e;
  switch (f) {
    case DepthNever: return false;
    case DepthLess: return z < s;
    case DepthEqual: return z == s;
    case DepthLequal: return z <= s;
    case DepthGreater: return z > s;
    case DepthNotequal: return z != s;
    case DepthGequal: return z >= s;
    default: return true;  // DepthAlways
  }
}

bool rs_depth(const fmt::draw_state_t& st, const fmt::frag_t& f, FrameBuffer& fb) {
  const size_t a = FrameBuffer::addr(f.x, f.y);
  const uint32_t z = uint32_t(f.attr[fmt::ATTR_Z]);
  const bool pass = !st.depth_test || rs_depth_compare(st.depth_func, z, fb.depth_at(a));
  if (pass && st.depth_write) fb.write_depth(a, z);
  return pass;
}

}  // namespace rs
