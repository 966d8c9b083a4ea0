// rs_tex_addr: rs_tex_sample's address stage (A). The descriptor table, and
// every level's footprint of a request, computed as the request is taken.
//
// For each level of the request (one, or two for a trilinear sample with a
// non-zero mip weight f; rs_tex_sample's header has the arithmetic): the
// word and an enable per bank, the bank of each footprint position q = {j, i}
// (texel (x_i, y_j)), the weights a (of x_1) and b (of y_1). The request
// offers its levels one a clock on valid_o / ready_i (level_o: which), the
// last with last_o; it is taken off valid_i in the clock its last level
// moves on (or while the stage is empty). The arithmetic sits in the enable
// branch of the registers it loads: computed only as a request is taken.
module rs_tex_addr
  import rs_pkg::*;
#(
  parameter type user_t = logic  // carried beside each request, unchanged
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,

  input  logic                          desc_wr_en_i,  // write entry desc_wr_idx_i (while idle)
  input  logic [TEX_DESC_IDX_BITS-1:0]  desc_wr_idx_i,
  input  tex_desc_t                     desc_wr_i,

  input  logic                          valid_i,       // request offered; holds until taken
  output logic                          ready_o,
  input  tex_req_t                      req_i,
  input  user_t                         user_i,

  output logic                          valid_o,       // a level's footprint; holds until taken
  input  logic                          ready_i,
  output logic [TEX_BANKS-1:0][TEX_BANK_ADDR_BITS-1:0] word_o,  // the word read in each bank
  output logic [TEX_BANKS-1:0]          en_o,          // the banks read
  output logic [3:0][TEX_BANK_SEL_BITS-1:0] sel_o,     // the bank of footprint position q
  output logic [TEX_SUBTEXEL_BITS-1:0]  wx_o,          // weight a of x_1
  output logic [TEX_SUBTEXEL_BITS-1:0]  wy_o,          // weight b of y_1
  output logic [LOD_FRAC_BITS-1:0]      f_o,           // the second level's weight f
  output logic                          first_o,       // the first level of two
  output logic                          second_o,      // the second level of two
  output user_t                         user_o,
  output logic                          busy_o         // a request held
);

  localparam int unsigned Banks  = TEX_BANKS;
  localparam int unsigned WordW  = TEX_BANK_ADDR_BITS;
  localparam int unsigned SideW  = TEX_LOG2_MAX;        // a wrapped texel index's bits
  localparam int unsigned WtW    = TEX_SUBTEXEL_BITS;
  localparam int unsigned MipW   = LOD_FRAC_BITS;
  localparam int unsigned LamW   = TEX_LEVEL_BITS + LOD_FRAC_BITS;  // clamped lambda, unsigned

  if (TEX_BANKS != 4 || TEX_BANK_SEL_BITS != 2) begin : g_bad_banks
    $fatal(1, "rs_tex_addr: TEX_BANKS %0d: the footprint takes 4 banks by the parity of x and y",
           TEX_BANKS);
  end
  if (TEX_COORD_FRAC_BITS != TEX_LOG2_MAX + TEX_SUBTEXEL_BITS) begin : g_bad_coord
    $fatal(1, "rs_tex_addr: TEX_COORD_FRAC_BITS %0d is not TEX_LOG2_MAX + TEX_SUBTEXEL_BITS = %0d",
           TEX_COORD_FRAC_BITS, TEX_LOG2_MAX + TEX_SUBTEXEL_BITS);
  end

  typedef logic [WordW-1:0]                 word_t;
  typedef logic signed [TEX_INDEX_BITS-1:0] index_t;
  typedef logic [SideW-1:0]                 side_t;
  typedef logic [TEX_LOG2_BITS-1:0]         log2_t;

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
        else $error("rs_tex_addr: descriptor %0d: log2 sides %0d x %0d, %0d levels",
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
  // The request's levels
  // ---------------------------------------------------------------------------
  logic a_valid_q;
  logic a_phase_q;   // the level offered: 0 first, 1 second of two
  logic a_two_q;     // the request held samples two levels
  logic a_last, a_move, a_adv;

  assign a_last  = !a_two_q || a_phase_q;
  assign a_move  = a_valid_q && ready_i;
  assign a_adv   = !a_valid_q || (a_move && a_last);
  assign ready_o = a_adv;

  word_t                   a_word_q [2][Banks];  // per level, the word read in each bank
  logic [Banks-1:0]        a_en_q   [2];         // per level, the banks read
  logic [Banks-1:0][1:0]   a_sel_q  [2];         // per level, the bank of footprint position q
  logic [WtW-1:0]          a_wx_q   [2];         // per level, the weight of x1 (a)
  logic [WtW-1:0]          a_wy_q   [2];         // and of y1 (b)
  logic [MipW-1:0]         a_f_q;                // the second level's weight f
  user_t                   a_user_q;
  // Per level, its words in each bank, [lo, hi): only what the assertion below reads (no
  // other reader: synthesis drops them).
  word_t                   a_lo_q   [2];
  logic [WordW:0]          a_hi_q   [2];
  logic [TEX_LEVEL_BITS-1:0] a_k_q;              // the first level (the cover points')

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
      else if (req_i.coord.lod > LOD_BITS'($signed({1'b0, top, {MipW{1'b0}}})))
        lam = {top, {MipW{1'b0}}};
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
      a_k_q    <= k0;
      a_f_q    <= f;
      a_user_q <= user_i;
      // The second level only for a two-level request (hardware computes both side by
      // side; the simulator skips the one not used).
      for (int unsigned p = 0; p < 2; p++) if (p == 0 || (flt == TexTrilinear && f != '0)) begin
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
            else $error("rs_tex_addr: two texels of one footprint in bank %0d", bk);
          en[bk]        = 1'b1;
          wd[bk]        = w;
          a_sel_q[p][q] <= bk;
        end
        a_word_q[p] <= wd;
        a_en_q[p] <= en;
        a_lo_q[p] <= base;
        a_hi_q[p] <= (WordW+1)'(base)
                     + ((WordW+1)'(1) << (32'(row_sh) + (lhk > 0 ? 32'(lhk) - 1 : 0)));
      end
    end
  end

  always_comb begin
    for (int unsigned b = 0; b < Banks; b++) word_o[b] = a_word_q[a_phase_q][b];
  end

  // Every texel read lies in its level: each bank's word within the level's words of that bank
  // (so inside the texture, and inside the memory).
  always_ff @(posedge clk_i) begin
    if (a_valid_q) begin  // reset low
      for (int unsigned b = 0; b < Banks; b++) begin
        assert (!en_o[b] || word_o[b] >= a_lo_q[a_phase_q]
                && (WordW+1)'(word_o[b]) < a_hi_q[a_phase_q])
          else $error("rs_tex_addr: bank %0d reads word %0d, outside its level's [%0d, %0d)", b,
                      word_o[b], a_lo_q[a_phase_q], a_hi_q[a_phase_q]);
      end
    end
  end
  assign valid_o  = a_valid_q;
  assign en_o     = a_en_q[a_phase_q];
  assign sel_o    = a_sel_q[a_phase_q];
  assign wx_o     = a_wx_q[a_phase_q];
  assign wy_o     = a_wy_q[a_phase_q];
  assign f_o      = a_f_q;
  assign first_o  = a_two_q && !a_phase_q;
  assign second_o = a_two_q && a_phase_q;
  assign user_o   = a_user_q;
  assign busy_o   = a_valid_q;

  // Cover points: each filter and each wrap on either axis as a request is taken, each level
  // read (0 to 11: textures up to 2048 x 2048), and a trilinear sample between two levels.
  if (TEX_LEVELS_MAX != 12) begin : g_cover_levels
    $fatal(1, "rs_tex_addr: the cover points list levels 0 to 11, not %0d levels",
           TEX_LEVELS_MAX);
  end
  logic [TEX_LEVEL_BITS-1:0] a_level;
  logic                      a_take;
  assign a_level = a_phase_q ? a_k_q + 1'b1 : a_k_q;
  assign a_take  = a_adv && valid_i;
  c_nearest: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.filter == TexNearest);
  c_bilinear: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.filter == TexBilinear);
  c_nearest_mip_nearest: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.filter == TexNearestMipNearest);
  c_bilinear_mip_nearest: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.filter == TexBilinearMipNearest);
  c_trilinear: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.filter == TexTrilinear);
  c_wrap_u_repeat: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.wrap_u == WrapRepeat);
  c_wrap_u_clamp_to_edge: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.wrap_u == WrapClampToEdge);
  c_wrap_u_mirrored_repeat: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.wrap_u == WrapMirroredRepeat);
  c_wrap_v_repeat: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.wrap_v == WrapRepeat);
  c_wrap_v_clamp_to_edge: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.wrap_v == WrapClampToEdge);
  c_wrap_v_mirrored_repeat: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_take && req_i.sampler.wrap_v == WrapMirroredRepeat);
  c_level_0: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(0));
  c_level_1: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(1));
  c_level_2: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(2));
  c_level_3: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(3));
  c_level_4: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(4));
  c_level_5: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(5));
  c_level_6: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(6));
  c_level_7: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(7));
  c_level_8: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(8));
  c_level_9: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(9));
  c_level_10: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(10));
  c_level_11: cover property (@(posedge clk_i) disable iff (!rst_ni)
      a_valid_q && a_level == TEX_LEVEL_BITS'(11));
  c_two_levels: cover property (@(posedge clk_i) disable iff (!rst_ni) a_valid_q && a_two_q);

endmodule
