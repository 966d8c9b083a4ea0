// tex_*: rs_tex_sample (rtl_tex_sample_test) with its texel memory and descriptor table (the
// host's write ports brought out), a 16-bit tag as its user bits, banks of
// 2^TEX_BENCH_BANK_ADDR_BITS words (the full 2^TEX_BANK_ADDR_BITS would add 32 MiB to reset to
// every bench's model).
`ifdef RS_BENCH_PORTS
  , `RS_IN_LOW(tex_desc_wr_en_i)
  , input  logic [TEX_DESC_IDX_BITS-1:0] tex_desc_wr_idx_i
  , input  tex_desc_t                    tex_desc_wr_i
  , `RS_IN_LOW(tex_mem_wr_en_i)
  , input  logic [TEX_MEM_ADDR_BITS-1:0] tex_mem_wr_addr_i
  , input  rgba8_t                       tex_mem_wr_data_i
  , `RS_SINK(tex),   input  tex_req_t tex_req_i,   input  logic [15:0] tex_tag_i  // user bits
  , `RS_SOURCE(tex), output rgba8_t   tex_texel_o, output logic [15:0] tex_tag_o
  , output logic                         tex_busy_o
  , output logic [TEX_COUNT_BITS-1:0]    tex_texels_o, tex_stalls_o
`else
  rs_tex_sample #(
    .user_t        (logic [15:0]),
    .BANK_ADDR_BITS(TEX_BENCH_BANK_ADDR_BITS)
  ) u_tex_sample (
    .clk_i, .rst_ni,
    .desc_wr_en_i (tex_desc_wr_en_i),
    .desc_wr_idx_i(tex_desc_wr_idx_i),
    .desc_wr_i    (tex_desc_wr_i),
    .mem_wr_en_i  (tex_mem_wr_en_i),
    .mem_wr_addr_i(tex_mem_wr_addr_i),
    .mem_wr_data_i(tex_mem_wr_data_i),
    .valid_i(tex_valid_i), .ready_o(tex_ready_o), .req_i(tex_req_i), .user_i(tex_tag_i),
    .valid_o(tex_valid_o), .ready_i(tex_ready_i), .texel_o(tex_texel_o), .user_o(tex_tag_o),
    .busy_o (tex_busy_o), .texels_o(tex_texels_o), .stalls_o(tex_stalls_o)
  );
  `RS_CHECK_IN(tex, ({tex_req_i, tex_tag_i}));
  `RS_CHECK_OUT(tex, ({tex_texel_o, tex_tag_o}), 1'b1);
`endif
