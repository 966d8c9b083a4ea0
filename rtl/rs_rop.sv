// rs_rop: the read-modify-write of the colour buffer in rs_core, between
// rs_depth and rs_color_write: a fragment of a draw that blends reads its
// destination pixel, rs_blend blends it with the fragment's colour, and the
// blended colour goes on to rs_color_write in the fragment's colour rows
// (ATTR_R .. ATTR_A; the other rows leave as they came).
//
//   pass beat -> D (destination read: the colour memory and its flags)
//             -> rs_blend (factors and products, rounding) -> colour beat
//
// The destination. The fragment's read is issued as D takes it; in the next
// clock the word and the tile's colour flag words are there, and a channel
// whose flag is 0 (not written since the clear) reads as the clear colour's
// channel, as the read-back port does. The memory holds its read data until
// the next read, and the next read is issued only as D hands its fragment to
// rs_blend, so a fragment waiting in D keeps its destination.
//
// The interlock. A fragment's destination is stale while another fragment of
// the same pixel is between its read and its write: in D, in rs_blend, or
// offered to rs_color_write and not yet taken (the memory returns old data
// when a read and a write of one address meet in a clock). A table of
// ROP_SLOTS slots holds the pixel of each fragment in flight, filled as D
// takes it and freed as its blended beat is taken; a fragment whose pixel is
// in the table waits at the input (interlocks_o counts those clocks). So
// fragments of one pixel blend in stream order, each on the colour the one
// before it wrote, and fragments of different pixels go through at one a
// clock (latency 3: D and rs_blend's two stages). A fragment back to back
// with one of its own pixel waits 3 clocks.
//
// Everything else passes by, combinationally: a fragment of a draw that does
// not blend (no destination read, no clock of latency, no register loaded)
// and every state token, each only while the pipeline is empty, so beats
// leave in the order they came. A token is latched as it passes: the blend
// state of the fragments behind it, still while the pipeline works (as
// rs_blend's state_i must be).
//
// Cost: rs_blend (8 multipliers of 8 x 8), D (a fragment, 32 bits of
// destination select), the table (ROP_SLOTS x (FB_ADDR_BITS + 1) flops and as
// many FB_ADDR_BITS comparators), a 32-bit counter.
module rs_rop
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic                                      clk_i,
  input  logic                                      rst_ni,
  input  logic                                      valid_i,
  output logic                                      ready_o,
  input  frag_beat_t                                beat_i,
  output logic                                      valid_o,
  input  logic                                      ready_i,
  output frag_beat_t                                beat_o,
  // colour memory read port: the word of rd_addr_o and its tile's flag words
  // (channel c's in bits c CLEAR_WORD_BITS and up), the clock after rd_en_o
  output logic                                      rd_en_o,
  output logic [FB_ADDR_BITS-1:0]                   rd_addr_o,
  input  logic [4*COLOR_BITS-1:0]                   rd_data_i,
  input  logic [COLOR_CHANNELS*CLEAR_WORD_BITS-1:0] rd_flags_i,
  // What a channel whose flag is 0 holds.
  input  logic [4*COLOR_BITS-1:0]                   clear_color_i,
  // Clocks a fragment waited on its pixel, since reset.
  output logic [ROP_COUNT_BITS-1:0]                 interlocks_o,
  output logic                                      busy_o
);

  if (ATTR_OUT_BITS[ATTR_R] != COLOR_BITS || ATTR_OUT_BITS[ATTR_G] != COLOR_BITS
      || ATTR_OUT_BITS[ATTR_B] != COLOR_BITS || ATTR_OUT_BITS[ATTR_A] != COLOR_BITS
      || COLOR_CHANNELS != 4) begin : g_bad_color
    $fatal(1, "rs_rop: the colour rows must have COLOR_BITS output bits, four channels");
  end
  if (ROP_SLOTS < 3) begin : g_bad_slots
    $fatal(1, "rs_rop: ROP_SLOTS (%0d) must hold the 3 fragments between a read and a write",
           ROP_SLOTS);
  end

  localparam int unsigned ColorRow [4] = '{ATTR_R, ATTR_G, ATTR_B, ATTR_A};
  typedef logic [FB_ADDR_BITS-1:0] addr_t;
  typedef logic [ROP_SLOT_BITS-1:0] slot_t;

  blend_state_t blend_q;  // the draw's, from its token
  frag_t        in_frag;
  draw_state_t  in_state;
  logic         in_prim, to_pipe, pipe_busy, bypass;
  addr_t        in_addr;
  assign in_frag = frag_t'(beat_i.body[$bits(frag_t)-1:0]);
  assign in_state = draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
  assign in_prim = beat_i.kind == BeatPrim;
  assign in_addr = {in_frag.y, in_frag.x};
  assign to_pipe = in_prim && blend_q.en;

  // ---------------------------------------------------------------------------
  // The in-flight table: the pixels between their read and their write, in order
  // ---------------------------------------------------------------------------
  logic [ROP_SLOTS-1:0] live_q;
  addr_t                slot_addr_q [ROP_SLOTS];
  slot_t                head_q, tail_q;  // the oldest fragment's slot, the next free one
  logic                 hazard, push, pop;
  always_comb begin
    hazard = 1'b0;
    for (int unsigned i = 0; i < ROP_SLOTS; i++) hazard |= live_q[i] && slot_addr_q[i] == in_addr;
  end

  // ---------------------------------------------------------------------------
  // D: the destination read
  // ---------------------------------------------------------------------------
  logic   d_valid_q, d_adv, take;
  frag_t  d_frag_q;
  rgba8_t d_src, d_dst;
  logic   bl_ready, bl_valid, bl_busy;
  rgba8_t bl_color;
  frag_t  bl_frag;

  assign d_adv   = d_valid_q && bl_ready;
  assign take    = valid_i && to_pipe && (!d_valid_q || d_adv) && !hazard;
  assign push    = take;
  assign pop     = bl_valid && ready_i;
  assign rd_en_o   = take;
  assign rd_addr_o = in_addr;

  always_comb begin
    automatic logic [CLEAR_PIX_BITS-1:0] bit_i = tile_bit({d_frag_q.y, d_frag_q.x});
    automatic logic [COLOR_BITS-1:0] d [4];
    for (int unsigned c = 0; c < 4; c++) begin
      d[c] = rd_flags_i[c*CLEAR_WORD_BITS + int'(bit_i)]
             ? rd_data_i[c*COLOR_BITS +: COLOR_BITS] : clear_color_i[c*COLOR_BITS +: COLOR_BITS];
    end
    d_dst = '{a: d[3], b: d[2], g: d[1], r: d[0]};
    d_src = '{a: COLOR_BITS'(d_frag_q.attr[ATTR_A]), b: COLOR_BITS'(d_frag_q.attr[ATTR_B]),
              g: COLOR_BITS'(d_frag_q.attr[ATTR_G]), r: COLOR_BITS'(d_frag_q.attr[ATTR_R])};
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      d_valid_q    <= 1'b0;
      live_q       <= '0;
      head_q       <= '0;
      tail_q       <= '0;
      interlocks_o <= '0;
      blend_q      <= DRAW_STATE_RESET.blend;
    end else begin
      if (!d_valid_q || d_adv) d_valid_q <= take;
      if (push) begin
        live_q[tail_q] <= 1'b1;
        tail_q         <= tail_q + 1'b1;
      end
      if (pop) begin
        live_q[head_q] <= 1'b0;
        head_q         <= head_q + 1'b1;
      end
      if (valid_i && to_pipe && hazard) interlocks_o <= interlocks_o + 1'b1;
      if (bypass && ready_i && !in_prim) blend_q <= in_state.blend;
    end
  end

  always_ff @(posedge clk_i) begin
    if (take) begin
      d_frag_q            <= in_frag;
      slot_addr_q[tail_q] <= in_addr;
    end
  end

  // rs_blend's clock runs only while it holds a fragment or D offers one (rs_clock_gate).
  logic bl_clk;
  rs_clock_gate u_blend_cg (
    .clk_i,
    .rst_ni,
    .en_i (d_valid_q || bl_busy),
    .clk_o(bl_clk)
  );

  rs_blend #(
    .user_t(frag_t)
  ) u_blend (
    .clk_i  (bl_clk),
    .rst_ni,
    .state_i(blend_q),
    .valid_i(d_valid_q),
    .ready_o(bl_ready),
    .src_i  (d_src),
    .dst_i  (d_dst),
    .user_i (d_frag_q),
    .valid_o(bl_valid),
    .ready_i(ready_i),
    .color_o(bl_color),
    .user_o (bl_frag),
    .busy_o (bl_busy)
  );

  // ---------------------------------------------------------------------------
  // The output: the blended fragment, or the beat passing by
  // ---------------------------------------------------------------------------
  assign pipe_busy = d_valid_q || bl_busy;
  assign bypass    = valid_i && !to_pipe && !pipe_busy;
  assign ready_o   = to_pipe ? (!d_valid_q || d_adv) && !hazard : (!pipe_busy && ready_i);
  assign valid_o   = bl_valid || bypass;

  always_comb begin
    automatic frag_t f = bl_frag;
    automatic logic [COLOR_BITS-1:0] c [4] = '{bl_color.r, bl_color.g, bl_color.b, bl_color.a};
    for (int unsigned k = 0; k < 4; k++) f.attr[ColorRow[k]] = FRAG_ATTR_BITS'(c[k]);
    beat_o = '0;
    if (bl_valid) begin
      beat_o.kind = BeatPrim;
      beat_o.body = $bits(beat_o.body)'(f);
    end else begin
      beat_o = beat_i;
    end
  end

  assign busy_o = pipe_busy;

  // A lint sink: a token's fields for other units. Not traced: with neither
  // reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_state;
  assign unused_state = ^in_state;
  /* verilator tracing_on */

  // The blend never reads a pixel whose write is pending: checked against the fragments in D and
  // offered at the output, apart from the table that keeps it so.
  always_ff @(posedge clk_i) begin
    assert (!(take && (d_valid_q && addr_t'({d_frag_q.y, d_frag_q.x}) == in_addr
                       || bl_valid && addr_t'({bl_frag.y, bl_frag.x}) == in_addr)))
      else $error("rs_rop: pixel (%0d, %0d) read while a write of it is pending", in_frag.x,
                  in_frag.y);
  end

  // The table's live slots are one run, from the oldest (head_q) to the slot before the next
  // free one (tail_q): a slot freed or filled out of turn would hide a pending write.
  logic table_run;
  always_comb begin
    automatic int unsigned n = $countones(live_q);
    table_run = slot_t'(head_q + slot_t'(n)) == tail_q;
    for (int unsigned i = 0; i < ROP_SLOTS; i++) begin
      table_run &= live_q[slot_t'(head_q + slot_t'(i))] == (i < n);
    end
  end
  always_ff @(posedge clk_i) begin
    assert (table_run)
      else $error("rs_rop: live slots %b of the in-flight table are not one run from %0d to %0d",
                  live_q, head_q, tail_q);
  end

  // The table never overflows: at most 3 fragments between a read and a write.
  always_ff @(posedge clk_i) begin
    assert (!(push && live_q[tail_q] && !(pop && head_q == tail_q)))
      else $error("rs_rop: the in-flight table overflows");
  end

  // Cover point: the interlock holds a fragment on its pixel's pending write.
  c_interlock: cover property (@(posedge clk_i) disable iff (!rst_ni) valid_i && to_pipe && hazard);

endmodule
