// FaultInjection (fault_injection.hpp): rs_core's fault port, raised for one clock.
#include "harness/fault_injection.hpp"

#include "Vrs_core.h"
#include "Vrs_core___024root.h"
#include "core_sim.hpp"
#include "harness/ports.hpp"

namespace rs {

FaultInjection::FaultInjection(const StallPlan& plan, bool& upset_pass, std::optional<uint64_t>& upset_x)
    : tri_(plan.fault_tri), y_(plan.fault_y), upset_pass_(upset_pass), upset_x_(upset_x) {
  upset_x_.reset();
}

// A draw that ends in between (an assertion in that edge) leaves the port low.
FaultInjection::~FaultInjection() {
  if (raised_) raised_->fault_i = 0;
}

void FaultInjection::settled(DrawLoop& d) {
  const auto& r = *d.core.rootp;
  // A fragment leaves rs_interp in this clock with another after it in its
  // span: rs_interp takes its next span (its ready, fifo_ready_c) only as a
  // span's last fragment (or a token) leaves.
  if (tri_ && !upset_x_ && r.rs_core__DOT__interp_valid && r.rs_core__DOT__interp_ready &&
      !r.rs_core__DOT__fifo_ready_c) {
    const uint32_t* w = r.rs_core__DOT__interp_beat.data();
    constexpr int frag_at = fmt::interp_frag_t::WIDTH - fmt::frag_t::WIDTH;  // frag above tex in the body
    if (port::packed_kind<fmt::interp_beat_t>(w) == fmt::beat_kind_e::BeatPrim &&
        fmt::frag_t::unpack_tri_id(w, frag_at) == *tri_ && fmt::frag_t::unpack_y(w, frag_at) == y_) {
      // The edge that steps the interpolator to the next pixel loads the
      // red register's next value upset: that pixel and the rest of the span
      // come out wrong.
      upset_x_ = fmt::frag_t::unpack_x(w, frag_at) + 1;
      raise(d.core, fmt::fault_t{.pass_beat = 0, .interp_red = 1});
    }
  }
  // The depth unit's beat waits on the colour write: this edge, which leaves
  // it offered, flips a bit of it.
  if (upset_pass_ && r.rs_core__DOT__pass_valid && !r.rs_core__DOT__pass_ready) {
    raise(d.core, fmt::fault_t{.pass_beat = 1, .interp_red = 0});
    upset_pass_ = false;
  }
}

void FaultInjection::raise(Vrs_core& core, const fmt::fault_t& f) {
  uint32_t w = 0;
  f.pack(&w);
  core.fault_i |= w;
  raised_ = &core;
}

void FaultInjection::clocked(DrawLoop& d) {
  (void)d;
  if (raised_) {
    raised_->fault_i = 0;
    raised_ = nullptr;
  }
}

}  // namespace rs
