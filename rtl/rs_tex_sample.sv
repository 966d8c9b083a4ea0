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
//   A, address: every level's footprint is computed as the request is taken
//     (in the enable branch of its registers) and held: per level a word and
//     an enable per bank, the bank of each footprint position, the weights. A
//     two-level request stays two clocks, one read per level.
//   B, fetch: the banks (rs_ram) are read in the clock A hands a level to B;
//     the words are there while B holds it (a bank's output holds until the
//     next read, which comes only when B's beat moves on).
//   C, filter and output: the texels routed out of the banks, S of each
//     channel; the first level of two goes into the blend's accumulator, the
//     last one with it into the rounded result.
// One bilinear (or nearest, or MipNearest) sample a clock; a trilinear sample
// with f != 0 one per two clocks. Latency 3 clocks.
module rs_tex_sample
  import rs_pkg::*;
#(
  parameter type user_t = logic  // carried beside each request, unchanged
) (
  input  logic                         clk_i,
  input  logic                         rst_ni,

  // Host side, written while the unit is idle
  input  logic                         desc_wr_en_i,   // write descriptor desc_wr_idx_i
  input  logic [TEX_DESC_IDX_BITS-1:0] desc_wr_idx_i,
  input  tex_desc_t                    desc_wr_i,
  input  logic                         mem_wr_en_i,    // write a texel: bank addr[1:0], word addr >> 2
  input  logic [TEX_MEM_ADDR_BITS-1:0] mem_wr_addr_i,
  input  rgba8_t                       mem_wr_data_i,

  // Requests
  input  logic                         valid_i,        // request offered; holds with req_i, user_i until taken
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
  output logic [TEX_COUNT_BITS-1:0]    stalls_o        // clocks a result waited on ready_i since reset
);

  localparam int unsigned Banks  = TEX_BANKS;
  localparam int unsigned WordW  = TEX_BANK_ADDR_BITS;
  localparam int unsigned SideW  = TEX_LOG2_MAX;        // a wrapped texel index, 0 .. 2^TEX_LOG2_MAX - 1
  localparam int unsigned WtW    = TEX_SUBTEXEL_BITS;
  localparam int unsigned MipW   = LOD_FRAC_BITS;
  localparam int unsigned LamW   = TEX_LEVEL_BITS + LOD_FRAC_BITS;  // clamped lambda, unsigned

  if (TEX_BANKS != 4 || TEX_BANK_SEL_BITS != 2) begin : g_bad_banks
    $fatal(1, "rs_tex_sample: TEX_BANKS %0d: the footprint takes 4 banks by the parity of x and y",
           TEX_BANKS);
  end
  if (TEX_COORD_FRAC_BITS != TEX_LOG2_MAX + TEX_SUBTEXEL_BITS) begin : g_bad_coord
    $fatal(1, "rs_tex_sample: TEX_COORD_FRAC_BITS %0d is not TEX_LOG2_MAX + TEX_SUBTEXEL_BITS = %0d",
           TEX_COORD_FRAC_BITS, TEX_LOG2_MAX + TEX_SUBTEXEL_BITS);
  end
  if (TEX_SHIFT != 2 * TEX_SUBTEXEL_BITS + LOD_FRAC_BITS
      || TEX_BLEND_BITS < COLOR_BITS + TEX_SHIFT) begin : g_bad_blend
    $fatal(1, "rs_tex_sample: TEX_SHIFT %0d or TEX_BLEND_BITS %0d do not hold the blend", TEX_SHIFT,
           TEX_BLEND_BITS);
  end

  typedef logic [WordW-1:0]             word_t;
  typedef logic signed [TEX_INDEX_BITS-1:0] index_t;
  typedef logic [SideW-1:0]             side_t;
  typedef logic [TEX_LOG2_BITS-1:0]     log2_t;
  typedef logic [TEX_TEXEL_BITS-1:0]    texel_t;
  typedef logic [TEX_BLEND_BITS-1:0]    blend_t;  // S, T and every product of the filter

  // ---------------------------------------------------------------------------
  // Descriptor table
  // ---------------------------------------------------------------------------
  tex_desc_t desc_q [TEX_DESCS];

  always_ff @(posedge clk_i) begin
    if (desc_wr_en_i) desc_q[desc_wr_idx_i] <= desc_wr_i;
  end

  // A descriptor the addressing can follow: sides up to 2^TEX_LOG2_MAX, levels no more
  // than the pyramid has (the host's packing writes no other).
  always_ff @(posedge clk_i) begin
    if (desc_wr_en_i) begin
      assert (32'(desc_wr_i.log2_w) <= TEX_LOG2_MAX && 32'(desc_wr_i.log2_h) <= TEX_LOG2_MAX
              && desc_wr_i.levels <= TEX_LEVEL_BITS'(desc_wr_i.log2_w > desc_wr_i.log2_h
                                                     ? desc_wr_i.log2_w : desc_wr_i.log2_h) + 1'b1)
        else $error("rs_tex_sample: descriptor %0d: log2 sides %0d x %0d, %0d levels",
                    desc_wr_idx_i, desc_wr_i.log2_w, desc_wr_i.log2_h, desc_wr_i.levels);
    end
  end

  // ---------------------------------------------------------------------------
  // Addressing functions (narrow results)
  // ---------------------------------------------------------------------------
  // Index i wrapped to [0, 2^lw).
  function automatic side_t tex_wrap(tex_wrap_e mode, index_t i, log2_t lw);
    logic [SideW:0] side;
    index_t         top;
    side = (SideW+1)'(1) << lw;
    top  = index_t'(side) - index_t'(1);
    unique case (mode)
      WrapClampToEdge:    return i < 0 ? '0 : i > top ? side_t'(top) : side_t'(i);
      // i mod 2 side is below side when bit lw of i is 0; else it mirrors to ~i mod side.
      WrapMirroredRepeat: return (index_t'(side) & i) != '0 ? side_t'(~i & top) : side_t'(i & top);
      default:            return side_t'(i & top);  // WrapRepeat
    endcase
  endfunction

  // The words of every level below k in each bank.
  function automatic word_t level_offset(log2_t lw, log2_t lh, logic [TEX_LEVEL_BITS-1:0] k);
    word_t off;
    off = '0;
    for (int unsigned j = 0; j < TEX_LEVELS_MAX; j++) begin
      if (j < 32'(k)) begin
        automatic int unsigned bw = 32'(lw) > j + 1 ? 32'(lw) - j - 1 : 0;
        automatic int unsigned bh = 32'(lh) > j + 1 ? 32'(lh) - j - 1 : 0;
        off = off + (word_t'(1) << (bw + bh));
      end
    end
    return off;
  endfunction

  // ---------------------------------------------------------------------------
  // Stage control
  // ---------------------------------------------------------------------------
  logic a_valid_q, b_valid_q, c_valid_q;
  logic a_phase_q;   // the level A offers: 0 first, 1 second of two
  logic a_two_q;     // the request held in A samples two levels
  logic a_last, a_move, a_adv, b_move, b_adv, c_adv;

  assign a_last  = !a_two_q || a_phase_q;
  assign c_adv   = !c_valid_q || ready_i;
  assign b_move  = b_valid_q && c_adv;
  assign b_adv   = !b_valid_q || b_move;
  assign a_move  = a_valid_q && b_adv;
  assign a_adv   = !a_valid_q || (a_move && a_last);
  assign ready_o = a_adv;

  // ---------------------------------------------------------------------------
  // Stage A: the footprints of the request's levels
  // ---------------------------------------------------------------------------
  word_t                   a_word_q [2][Banks];  // per level, the word read in each bank
  logic [Banks-1:0]        a_en_q   [2];         // per level, the banks read
  logic [Banks-1:0][1:0]   a_sel_q  [2];         // per level, the bank of footprint position p
  logic [WtW-1:0]          a_wx_q   [2];         // per level, the weight of x1 (a)
  logic [WtW-1:0]          a_wy_q   [2];         // and of y1 (b)
  logic [MipW-1:0]         a_f_q;                // the second level's weight f
  user_t                   a_user_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      a_valid_q <= 1'b0;
      a_phase_q <= 1'b0;
    end else begin
      if (a_adv) begin
        a_valid_q <= valid_i;
        a_phase_q <= 1'b0;
      end else if (a_move) begin
        a_phase_q <= 1'b1;
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (a_adv && valid_i) begin
      automatic tex_desc_t                 d   = desc_q[req_i.sampler.tex];
      automatic tex_filter_e               flt = req_i.sampler.filter;
      automatic logic [TEX_LEVEL_BITS-1:0] top = d.levels == '0 ? '0 : d.levels - 1'b1;
      automatic logic [LamW-1:0]           lam;
      automatic logic [TEX_LEVEL_BITS-1:0] k0;
      automatic logic [MipW-1:0]           f;
      automatic logic                      linear;
      // lambda clamped to [0, top]
      if (req_i.coord.lod < 0) lam = '0;
      else if (req_i.coord.lod > LOD_BITS'($signed({1'b0, top, {MipW{1'b0}}}))) lam = {top, {MipW{1'b0}}};
      else lam = LamW'(req_i.coord.lod);
      f      = '0;
      linear = 1'b1;
      unique case (flt)
        TexNearest: begin
          k0     = '0;
          linear = 1'b0;
        end
        TexBilinear: k0 = '0;
        TexNearestMipNearest: begin
          k0     = TEX_LEVEL_BITS'((lam + LamW'(1 << (MipW - 1))) >> MipW);
          linear = 1'b0;
        end
        TexBilinearMipNearest: k0 = TEX_LEVEL_BITS'((lam + LamW'(1 << (MipW - 1))) >> MipW);
        TexTrilinear: begin
          k0 = lam[LamW-1:MipW];
          f  = lam[MipW-1:0];
        end
        default: begin  // no such filter: as TexNearest
          k0     = '0;
          linear = 1'b0;
        end
      endcase
      a_two_q  <= flt == TexTrilinear && f != '0;
      a_f_q    <= f;
      a_user_q <= user_i;
      for (int unsigned p = 0; p < 2; p++) begin
        automatic logic [TEX_LEVEL_BITS-1:0] k   = k0 + TEX_LEVEL_BITS'(p);
        automatic log2_t  lwk = d.log2_w > log2_t'(k) ? d.log2_w - log2_t'(k) : '0;
        automatic log2_t  lhk = d.log2_h > log2_t'(k) ? d.log2_h - log2_t'(k) : '0;
        automatic logic signed [TEX_FIX_BITS-1:0] sx, sy;
        automatic index_t ix0, iy0, ix1, iy1;
        automatic side_t  x [2];
        automatic side_t  y [2];
        automatic word_t  base = d.base + level_offset(d.log2_w, d.log2_h, k);
        automatic log2_t  row_sh = lwk > 0 ? lwk - 1'b1 : '0;
        automatic logic [Banks-1:0] en = '0;
        automatic word_t  wd [Banks] = '{default: '0};
        // s = floor(u 2^(lw(k) + 8)) (- 1/2 when linear), 8 sub-texel bits
        sx  = TEX_FIX_BITS'(req_i.coord.u) >>> (TEX_LOG2_MAX - 32'(lwk));
        sy  = TEX_FIX_BITS'(req_i.coord.v) >>> (TEX_LOG2_MAX - 32'(lhk));
        if (linear) begin
          sx = sx - TEX_FIX_BITS'(TEX_WEIGHT_ONE / 2);
          sy = sy - TEX_FIX_BITS'(TEX_WEIGHT_ONE / 2);
        end
        ix0 = index_t'(sx >>> WtW);
        iy0 = index_t'(sy >>> WtW);
        ix1 = linear ? ix0 + index_t'(1) : ix0;
        iy1 = linear ? iy0 + index_t'(1) : iy0;
        x[0] = tex_wrap(req_i.sampler.wrap_u, ix0, lwk);
        x[1] = tex_wrap(req_i.sampler.wrap_u, ix1, lwk);
        y[0] = tex_wrap(req_i.sampler.wrap_v, iy0, lhk);
        y[1] = tex_wrap(req_i.sampler.wrap_v, iy1, lhk);
        a_wx_q[p] <= linear ? sx[WtW-1:0] : '0;
        a_wy_q[p] <= linear ? sy[WtW-1:0] : '0;
        // Position q = {j, i}: texel (x[i], y[j]) in bank {y[j] & 1, x[i] & 1}.
        for (int unsigned q = 0; q < 4; q++) begin
          automatic side_t      xi = x[q & 1];
          automatic side_t      yj = y[q >> 1];
          automatic logic [1:0] bk = {yj[0], xi[0]};
          automatic word_t      w  = base + (word_t'(yj) >> 1 << row_sh) + (word_t'(xi) >> 1);
          // Two positions in one bank are one texel (module header): one read serves both.
          assert (!en[bk] || wd[bk] == w)
            else $error("rs_tex_sample: two texels of one footprint in bank %0d", bk);
          en[bk]        = 1'b1;
          wd[bk]        = w;
          a_sel_q[p][q] <= bk;
        end
        a_word_q[p] <= wd;
        a_en_q[p] <= en;
      end
    end
  end

  // ---------------------------------------------------------------------------
  // The banks: read in the clock A hands a level to B
  // ---------------------------------------------------------------------------
  texel_t bank_data [Banks];
  logic   [Banks-1:0] rd_en;

  assign rd_en = a_move ? a_en_q[a_phase_q] : '0;

  for (genvar b = 0; b < Banks; b++) begin : g_bank
    rs_ram #(
      .WIDTH    (TEX_TEXEL_BITS),
      .ADDR_BITS(WordW)
    ) u_ram (
      .clk_i,
      .rd_en_i  (rd_en[b]),
      .rd_addr_i(a_word_q[a_phase_q][b]),
      .rd_data_o(bank_data[b]),
      .wr_en_i  (mem_wr_en_i && mem_wr_addr_i[TEX_BANK_SEL_BITS-1:0] == TEX_BANK_SEL_BITS'(b)),
      .wr_addr_i(mem_wr_addr_i[TEX_MEM_ADDR_BITS-1:TEX_BANK_SEL_BITS]),
      .wr_data_i(mem_wr_data_i)
    );
  end

  // ---------------------------------------------------------------------------
  // Stage B: one level's fetch
  // ---------------------------------------------------------------------------
  logic [Banks-1:0][1:0] b_sel_q;
  logic [WtW-1:0]        b_wx_q, b_wy_q;
  logic [MipW-1:0]       b_f_q;
  logic                  b_first_q;   // the first level of two: into the accumulator
  logic                  b_second_q;  // the second level of two: with the accumulator
  user_t                 b_user_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)    b_valid_q <= 1'b0;
    else if (b_adv) b_valid_q <= a_move;
  end

  always_ff @(posedge clk_i) begin
    if (a_move) begin
      b_sel_q    <= a_sel_q[a_phase_q];
      b_wx_q     <= a_wx_q[a_phase_q];
      b_wy_q     <= a_wy_q[a_phase_q];
      b_f_q      <= a_f_q;
      b_first_q  <= a_two_q && !a_phase_q;
      b_second_q <= a_two_q && a_phase_q;
      b_user_q   <= a_user_q;
    end
  end

  // ---------------------------------------------------------------------------
  // Stage C: filter, blend, round; the output register
  // ---------------------------------------------------------------------------
  blend_t                    acc_q [4];  // (256 - f) S of the first level, per channel
  rgba8_t                    c_texel_q;
  user_t                     c_user_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)      c_valid_q <= 1'b0;
    else if (b_move)  c_valid_q <= !b_first_q;
    else if (ready_i) c_valid_q <= 1'b0;
  end

  always_ff @(posedge clk_i) begin
    if (b_move) begin
      automatic texel_t t [4];
      automatic logic [TEX_TEXEL_BITS-1:0] out = '0;
      for (int unsigned q = 0; q < 4; q++) t[q] = bank_data[b_sel_q[q]];
      for (int unsigned c = 0; c < 4; c++) begin
        // Every term in blend_t, operands zero-extended: S < 2^TEX_BILIN_BITS, T < 2^TEX_BLEND_BITS.
        automatic blend_t wx1 = blend_t'(b_wx_q);
        automatic blend_t wy1 = blend_t'(b_wy_q);
        automatic blend_t wx0 = blend_t'(TEX_WEIGHT_ONE) - wx1;
        automatic blend_t wy0 = blend_t'(TEX_WEIGHT_ONE) - wy1;
        automatic blend_t h0  = blend_t'(t[0][c*COLOR_BITS +: COLOR_BITS]) * wx0
                              + blend_t'(t[1][c*COLOR_BITS +: COLOR_BITS]) * wx1;
        automatic blend_t h1  = blend_t'(t[2][c*COLOR_BITS +: COLOR_BITS]) * wx0
                              + blend_t'(t[3][c*COLOR_BITS +: COLOR_BITS]) * wx1;
        automatic blend_t s   = h0 * wy0 + h1 * wy1;
        automatic blend_t fw  = blend_t'(b_f_q);
        if (b_first_q) begin
          acc_q[c] <= s * (blend_t'(TEX_MIP_ONE) - fw);
        end else begin
          automatic blend_t tsum = b_second_q ? acc_q[c] + s * fw : s << MipW;
          tsum = tsum + blend_t'(1 << (TEX_SHIFT - 1));
          out[c*COLOR_BITS +: COLOR_BITS] = tsum[TEX_SHIFT +: COLOR_BITS];
        end
      end
      if (!b_first_q) begin
        c_texel_q <= rgba8_t'(out);
        c_user_q  <= b_user_q;
      end
    end
  end

  assign valid_o = c_valid_q;
  assign texel_o = c_texel_q;
  assign user_o  = c_user_q;
  assign busy_o  = a_valid_q || b_valid_q || c_valid_q;

  // ---------------------------------------------------------------------------
  // Counters
  // ---------------------------------------------------------------------------
  logic [TEX_COUNT_BITS-1:0] texels_q, stalls_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      texels_q <= '0;
      stalls_q <= '0;
    end else begin
      if (a_move)                texels_q <= texels_q + TEX_COUNT_BITS'($countones(rd_en));
      if (c_valid_q && !ready_i) stalls_q <= stalls_q + 1'b1;
    end
  end

  assign texels_o = texels_q;
  assign stalls_o = stalls_q;

endmodule
