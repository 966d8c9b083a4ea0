// clip_*: rs_clipper (rtl_clipper_test) with its union streams (clip_beat_t: triangles and the
// draws' state tokens), behind its clock gate; trivial accept and reject on (trivial_i).
`ifdef RS_BENCH_PORTS
  , `RS_SINK(clip),   input  clip_beat_t clip_tri_i
  , `RS_SOURCE(clip), output clip_beat_t clip_tri_o
  , output logic clip_accept_o, clip_reject_o, clip_clip_o, clip_clip_busy_o, clip_busy_o
`else
  logic clip_clk, clip_active;
  rs_clock_gate u_clip_cg (.clk_i, .rst_ni, .en_i(clip_active), .clk_o(clip_clk));

  rs_clipper u_clipper (
    .clk_i(clip_clk), .rst_ni,
    .valid_i(clip_valid_i), .ready_o(clip_ready_o), .beat_i(clip_tri_i), .trivial_i(1'b1),
    .valid_o(clip_valid_o), .ready_i(clip_ready_i), .beat_o(clip_tri_o),
    .accept_o(clip_accept_o), .reject_o(clip_reject_o), .clip_o(clip_clip_o),
    .clip_busy_o(clip_clip_busy_o), .busy_o(clip_busy_o), .active_o(clip_active)
  );
  `RS_CHECK_IN(clip, clip_tri_i);
  `RS_CHECK_OUT(clip, clip_tri_o, clip_active);
`endif
