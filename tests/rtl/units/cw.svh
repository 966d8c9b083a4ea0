// cw_*: rs_color_write (rtl_write_test) with its union stream in (frag_beat_t), its write port
// brought out (no memory).
`ifdef RS_BENCH_PORTS
  , input  logic cw_stall_i
  , `RS_SINK(cw), input frag_beat_t cw_frag_i
  , output logic                    cw_wr_en_o
  , output logic [FB_ADDR_BITS-1:0] cw_wr_addr_o
  , output logic [31:0]             cw_wr_data_o, cw_wr_mask_o
  , output logic [COLOR_CHANNELS*CLEAR_WORD_BITS-1:0] cw_wr_flags_o
`else
  rs_color_write u_color_write (
    .clk_i, .rst_ni, .stall_i(cw_stall_i),
    .valid_i(cw_valid_i), .ready_o(cw_ready_o), .beat_i(cw_frag_i),
    .wr_en_o(cw_wr_en_o), .wr_addr_o(cw_wr_addr_o), .wr_data_o(cw_wr_data_o),
    .wr_mask_o(cw_wr_mask_o), .wr_flags_o(cw_wr_flags_o)
  );
  `RS_CHECK_IN(cw, cw_frag_i);
`endif
