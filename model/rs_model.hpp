// The rastersim reference model: the bit-exact C++ mirror of rtl/.
//
// One function per RTL unit, same name, same integer arithmetic at the same
// widths (wider intermediates are __int128 where the RTL uses more than 64
// bits). The model is transaction-level: it says what each unit emits, not
// when; the RTL harness checks every stream against it in order.
//
// This header includes them all: each unit rtl/rs_X.sv has its model in
// rs_X.hpp and rs_X.cpp; rs_common.hpp holds what the units share (the
// attribute table's lookups, the draw state after reset), frame_buffer.hpp and
// tex_memory.hpp the memories, frame.hpp the frame a render produces. The
// model of rtl/rs_core.sv, the units chained, is rs_core.hpp.
#pragma once

#include "frame.hpp"
#include "frame_buffer.hpp"
#include "rs_common.hpp"
#include "tex_memory.hpp"

// The units, in the order of the pipeline.
#include "rs_clipper.hpp"
#include "rs_divider.hpp"
#include "rs_recip.hpp"
#include "rs_qdiv.hpp"
#include "rs_viewport.hpp"
#include "rs_cull.hpp"
#include "rs_setup.hpp"
#include "rs_setup_box.hpp"
#include "rs_setup_edges.hpp"
#include "rs_setup_planes.hpp"
#include "rs_span.hpp"
#include "rs_interp.hpp"
#include "rs_texture.hpp"
#include "rs_tex_coord.hpp"
#include "rs_tex_sample.hpp"
#include "rs_tex_addr.hpp"
#include "rs_tex_filter.hpp"
#include "rs_shading.hpp"
#include "rs_shade.hpp"
#include "rs_depth.hpp"
#include "rs_rop.hpp"
#include "rs_blend.hpp"
#include "rs_color_write.hpp"
#include "rs_clear.hpp"
