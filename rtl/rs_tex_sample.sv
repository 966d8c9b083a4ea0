// rs_tex_sample: the texture sampler. Addressing, a banked texel memory and
// the filter, one bilinear sample a clock.
//
// A request is a normalized coordinate (u, v: s5.19, 1.0 = the whole side), a
// level of detail lambda (8.8, biased and clamped upstream) and the sampler
// state (filter, wrap per axis, texture index: an entry of the descriptor
// table, which the host writes, as it writes the texel memory, while the unit
// is idle). user_i travels beside each request unchanged.
//
// Level. top = levels - 1, lam = clamp(lambda, 0, top): TexNearest and
//   TexBilinear use level 0; the MipNearest filters level floor(lam + 1/2)
//   (lambda <= 0, magnification: level 0); TexTrilinear levels k = floor(lam)
//   and k + 1, weighted 256 - f and f, f = lam's 8 fraction bits (f = 0, at
//   lambda <= 0 or at the top level: level k alone).
// Texel space. At level k the side is 2^lw(k), lw(k) = max(log2_w - k, 0).
//   Linear filters: s = floor(u 2^(lw(k) + 8)) - 128, the coordinate u 2^lw(k)
//   - 1/2 with 8 sub-texel bits, rounded down (exact for u's 19 fraction bits
//   at the largest side); texels i0 = floor(s / 256), i1 = i0 + 1, weight a =
//   s mod 256 (texel i1's; i0's is 256 - a). Nearest: i0 = i1 = floor(u
//   2^lw(k)), a = 0. Each index is wrapped on its own (Vulkan): repeat i mod
//   side, clamp to [0, side - 1], mirrored repeat (side - 1) - mirror((i mod 2
//   side) - side). Likewise v with log2_h.
// Banks. Texel (x, y) is in bank (x & 1) | (y & 1) << 1 (rs_formats.def has the
//   word). A wrapped footprint {x0, x1} x {y0, y1} has x0 and x1 of different
//   parity or equal: on a side >= 2 (even) wrapping moves consecutive indices
//   to consecutive or equal ones (repeat: mod an even side keeps parities
//   apart; clamp and mirror: equal at the edge or seam), and on a side of 1
//   both are 0. So two positions of the footprint in one bank are the same
//   texel: one read serves both (asserted), each bank is read at most once a
//   clock, and no footprint needs a second clock. Texels fetched = banks read.
// Filter, per channel, exact and rounded once. S = sum of t_ij wx_i wy_j, wx =
//   (256 - a, a), wy = (256 - b, b) (S exact, < 2^24); T = (256 - f) S_k + f
//   S_k+1 for a two-level sample, T = 256 S otherwise; the channel is (T +
//   2^23) >> 24: T / 2^24 rounded to nearest, ties up. T / 2^24 is a convex
//   combination of the texels used (weights >= 0 summing to 1), so it lies in
//   [min, max] of them, and rounding to nearest keeps it there (min and max
//   are integers). Nearest: S = 2^16 t, exactly t.
//
// Pipeline: three stages, each taking a beat when empty or when its own
// moves on (a stall at the output propagates back stage by stage; ready_o
// depends combinationally on ready_i):
//   A, address (rs_tex_addr, with the descriptor table): every level's
//     footprint is computed as the request is taken (in the enable branch of
//     its registers) and held: per level a word and an enable per bank, the
//     bank of each footprint position, the weights. A two-level request
//     stays two clocks, one read per level.
//   B, fetch (a register here; the banks are rs_tex_mem): the banks are read
//     in the clock A hands a level to B; the words are there while B holds
//     it (a bank's output holds until the next read, which comes only when
//     B's beat moves on).
//   C, filter and output (rs_tex_filter): the texels routed out of the
//     banks, S of each channel; the first level of two goes into the blend's
//     accumulator, the last one with it into the rounded result.
// One bilinear (or nearest, or MipNearest) sample a clock; a trilinear sample
// with f != 0 one per two clocks. Latency 3 clocks.
module rs_tex_sample
  import rs_pkg::*;
#(
  parameter type         user_t         = logic,  // carried beside each request, unchanged
  parameter int unsigned BANK_ADDR_BITS = TEX_BANK_ADDR_BITS  // words per bank (a bench's fewer)
) (
  input  logic                         clk_i,
  input  logic                         rst_ni,

  // Host side, written while the unit is idle
  input  logic                         desc_wr_en_i,   // write descriptor desc_wr_idx_i
  input  logic [TEX_DESC_IDX_BITS-1:0] desc_wr_idx_i,
  input  tex_desc_t                    desc_wr_i,
  input  logic                         mem_wr_en_i,    // a texel: bank addr[1:0], word addr >> 2
  input  logic [TEX_MEM_ADDR_BITS-1:0] mem_wr_addr_i,
  input  rgba8_t                       mem_wr_data_i,

  // Requests
  input  logic                         valid_i,        // holds with req_i, user_i until taken
  output logic                         ready_o,        // taken when valid_i && ready_o
  input  tex_req_t                     req_i,
  input  user_t                        user_i,

  // Filtered texels
  output logic                         valid_o,        // result offered; holds until taken
  input  logic                         ready_i,
  output rgba8_t                       texel_o,
  output user_t                        user_o,         // user_i of that request

  output logic                         busy_o,         // a request in the pipeline
  output logic [TEX_COUNT_BITS-1:0]    texels_o,       // texels read out of the banks since reset
  output logic [TEX_COUNT_BITS-1:0]    stalls_o        // clocks a result waited since reset
);

  // ---------------------------------------------------------------------------
  // Stage A: the footprints (rs_tex_addr)
  // ---------------------------------------------------------------------------
  logic                                     a_valid, a_busy, a_first, a_second;
  logic [TEX_BANKS-1:0][TEX_BANK_ADDR_BITS-1:0] a_word;
  logic [TEX_BANKS-1:0]                     a_en;
  logic [3:0][TEX_BANK_SEL_BITS-1:0]        a_sel;
  logic [TEX_SUBTEXEL_BITS-1:0]             a_wx, a_wy;
  logic [LOD_FRAC_BITS-1:0]                 a_f;
  user_t                                    a_user;
  logic                                     a_move, b_valid_q, b_move, b_adv, c_ready;

  rs_tex_addr #(
    .user_t(user_t)
  ) u_addr (
    .clk_i,
    .rst_ni,
    .desc_wr_en_i,
    .desc_wr_idx_i,
    .desc_wr_i,
    .valid_i,
    .ready_o,
    .req_i,
    .user_i,
    .valid_o (a_valid),
    .ready_i (b_adv),
    .word_o  (a_word),
    .en_o    (a_en),
    .sel_o   (a_sel),
    .wx_o    (a_wx),
    .wy_o    (a_wy),
    .f_o     (a_f),
    .first_o (a_first),
    .second_o(a_second),
    .user_o  (a_user),
    .busy_o  (a_busy)
  );

  // ---------------------------------------------------------------------------
  // The banks: read in the clock A hands a level to B
  // ---------------------------------------------------------------------------
  logic [TEX_BANKS-1:0]                     rd_en;
  logic [TEX_BANKS-1:0][TEX_TEXEL_BITS-1:0] bank_data;

  assign a_move = a_valid && b_adv;
  assign rd_en  = a_move ? a_en : '0;

  rs_tex_mem #(
    .BANK_ADDR_BITS(BANK_ADDR_BITS)
  ) u_mem (
    .clk_i,
    .wr_en_i  (mem_wr_en_i),
    .wr_addr_i(mem_wr_addr_i),
    .wr_data_i(mem_wr_data_i),
    .rd_en_i  (rd_en),
    .rd_word_i(a_word),
    .rd_data_o(bank_data)
  );

  // ---------------------------------------------------------------------------
  // Stage B: one level's fetch; the banks' words are there while it holds
  // ---------------------------------------------------------------------------
  logic [3:0][TEX_BANK_SEL_BITS-1:0] b_sel_q;
  logic [TEX_SUBTEXEL_BITS-1:0]      b_wx_q, b_wy_q;
  logic [LOD_FRAC_BITS-1:0]          b_f_q;
  logic                              b_first_q, b_second_q;
  user_t                             b_user_q;

  assign b_move = b_valid_q && c_ready;
  assign b_adv  = !b_valid_q || b_move;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)    b_valid_q <= 1'b0;
    else if (b_adv) b_valid_q <= a_move;
  end

  always_ff @(posedge clk_i) begin
    if (a_move) begin
      b_sel_q    <= a_sel;
      b_wx_q     <= a_wx;
      b_wy_q     <= a_wy;
      b_f_q      <= a_f;
      b_first_q  <= a_first;
      b_second_q <= a_second;
      b_user_q   <= a_user;
    end
  end

  // ---------------------------------------------------------------------------
  // Stage C: filter, blend, round (rs_tex_filter)
  // ---------------------------------------------------------------------------
  rs_tex_filter #(
    .user_t(user_t)
  ) u_filter (
    .clk_i,
    .rst_ni,
    .valid_i (b_valid_q),
    .ready_o (c_ready),
    .bank_i  (bank_data),
    .sel_i   (b_sel_q),
    .wx_i    (b_wx_q),
    .wy_i    (b_wy_q),
    .f_i     (b_f_q),
    .first_i (b_first_q),
    .second_i(b_second_q),
    .user_i  (b_user_q),
    .valid_o,
    .ready_i,
    .texel_o,
    .user_o
  );

  assign busy_o = a_busy || b_valid_q || valid_o;

  // ---------------------------------------------------------------------------
  // Counters
  // ---------------------------------------------------------------------------
  logic [TEX_COUNT_BITS-1:0] texels_q, stalls_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      texels_q <= '0;
      stalls_q <= '0;
    end else begin
      if (a_move)              texels_q <= texels_q + TEX_COUNT_BITS'($countones(rd_en));
      if (valid_o && !ready_i) stalls_q <= stalls_q + 1'b1;
    end
  end

  assign texels_o = texels_q;
  assign stalls_o = stalls_q;

endmodule
