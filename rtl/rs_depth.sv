// rs_depth: the depth test against the 24-bit depth buffer.
//
// Two stages around a synchronous memory: a fragment taken in one clock
// issues its read; in the next clock its stored depth is there, it is
// compared, and a passing fragment writes its depth (when depth writes are
// on) and leaves for the colour write. A failing fragment is dropped. The
// memory reads old data when a read and a write of the same address meet in
// one clock, so the last write is forwarded: back-to-back fragments at one
// pixel see each other. One fragment per clock sustained.
//
// The fast clear: with the depth the unit reads the tile's "written since
// the clear" flag word (same read, same stage), and a pixel whose flag is 0
// holds clear_depth_i, whatever the depth memory has. A depth write sets the
// pixel's flag with it (a bit-write mask, wr_flags_o, on the same write). A
// forwarded write is a written pixel: the forwarding needs no flag of its own.
// The fragment's depth is its attribute ATTR_Z (the attribute table's depth row).
// Draws: the draw's depth_test, depth_func and depth_write are latched as its
// state token is taken (the fragment ahead of it is judged in that clock
// with the state before); the token passes through the stage in order. With
// the test off every fragment passes and no depth is read; with writes off
// the buffer is left as it is.
// Fault injection (fault_flip_i, tied low but in the harness's tests of its
// checks): high in a clock, it flips bit 0 of the output register at that
// edge; the harness raises it while the beat waits, a beat that changes while
// offered, which rs_core's check of the pass stream must catch.
module rs_depth
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic                       clk_i,
  input  logic                       rst_ni,
  input  logic                       valid_i,
  output logic                       ready_o,
  input  frag_beat_t                 beat_i,
  output logic                       valid_o,    // a fragment that passed, or a token
  input  logic                       ready_i,
  output frag_beat_t                 beat_o,
  // depth memory port
  output logic                       rd_en_o,
  output logic [FB_ADDR_BITS-1:0]    rd_addr_o,
  input  logic [DEPTH_BITS-1:0]      rd_data_i,
  output logic                       wr_en_o,
  output logic [FB_ADDR_BITS-1:0]    wr_addr_o,
  output logic [DEPTH_BITS-1:0]      wr_data_o,
  // flag memory port: the word of tile_word(rd_addr_o), read with the depth, and
  // the bit-write mask of the pixel's flag, set with the depth write (wr_en_o)
  // in the word of tile_word(wr_addr_o)
  input  logic [CLEAR_WORD_BITS-1:0] rd_flags_i,
  output logic [CLEAR_WORD_BITS-1:0] wr_flags_o,
  input  logic [DEPTH_BITS-1:0]      clear_depth_i,  // what a pixel whose flag is 0 holds
  // The buffer was written elsewhere (clear): forget the last write.
  input  logic                       flush_i,
  output logic                       pass_o,     // a fragment passed this clock
  output logic                       fail_o,     // a fragment failed this clock
  output logic                       busy_o,
  input  logic                       fault_flip_i  // flips bit 0 of the output register (tests)
);

  if (ATTR_GROUP[ATTR_Z] != AttrDepth || ATTR_OUT_BITS[ATTR_Z] != DEPTH_BITS) begin : g_bad_z
    $fatal(1, "rs_depth: attribute ATTR_Z must be AttrDepth with DEPTH_BITS (%0d) output bits",
           DEPTH_BITS);
  end

  logic                    b_valid_q, b_valid_d;
  frag_beat_t              b_frag_q, b_frag_d;   // the beat in the second stage
  draw_state_t             state_q;              // the draw of the fragments taken from now on
  frag_t                   frag_i, b_frag;
  logic                    in_prim, b_prim;
  assign frag_i  = frag_t'(beat_i.body[$bits(frag_t)-1:0]);
  assign in_prim = beat_i.kind == BeatPrim;
  assign b_frag  = frag_t'(b_frag_q.body[$bits(frag_t)-1:0]);
  assign b_prim  = b_frag_q.kind == BeatPrim;
  logic                    fw_valid_q, fw_valid_d;  // the last write, for forwarding
  logic [FB_ADDR_BITS-1:0] fw_addr_q, fw_addr_d;
  logic [DEPTH_BITS-1:0]   fw_data_q, fw_data_d;

  logic [FB_ADDR_BITS-1:0] b_addr;
  logic [DEPTH_BITS-1:0]   stored;
  logic [DEPTH_BITS-1:0]   b_z;
  logic                    written, cmp, pass, b_done, take_in;

  // A token is taken only in the clock the fragment ahead of it leaves the
  // second stage (or while it is empty), and latched at that clock's edge:
  // the fragment in the second stage always belongs to the draw of state_q.
  assign b_addr  = {b_frag.y, b_frag.x};
  assign b_z     = DEPTH_BITS'(b_frag.attr[ATTR_Z]);
  assign written = rd_flags_i[tile_bit(b_addr)];
  assign stored  = fw_valid_q && fw_addr_q == b_addr ? fw_data_q
                 : written                           ? rd_data_i
                 :                                     clear_depth_i;
  always_comb begin
    unique case (state_q.depth_func)
      DepthNever:    cmp = 1'b0;
      DepthLess:     cmp = b_z < stored;
      DepthEqual:    cmp = b_z == stored;
      DepthLequal:   cmp = b_z <= stored;
      DepthGreater:  cmp = b_z > stored;
      DepthNotequal: cmp = b_z != stored;
      DepthGequal:   cmp = b_z >= stored;
      DepthAlways:   cmp = 1'b1;
      default:       cmp = 1'b1;
    endcase
  end
  assign pass    = !b_prim || !state_q.depth_test || cmp;
  assign b_done  = b_valid_q && (!pass || ready_i);
  assign ready_o = !b_valid_q || b_done;
  assign take_in = valid_i && ready_o;

  // No read for a token, nor for a fragment of a draw without the test.
  assign rd_en_o    = take_in && in_prim && state_q.depth_test;
  assign rd_addr_o  = {frag_i.y, frag_i.x};
  assign wr_en_o    = b_done && b_prim && pass && state_q.depth_write;
  assign wr_addr_o  = b_addr;
  assign wr_data_o  = b_z;
  assign wr_flags_o = tile_mask(b_addr);

  always_comb begin
    b_valid_d  = b_valid_q;
    b_frag_d   = b_frag_q;
    fw_valid_d = fw_valid_q;
    fw_addr_d  = fw_addr_q;
    fw_data_d  = fw_data_q;
    if (ready_o) begin
      b_valid_d = valid_i;
      if (valid_i) b_frag_d = beat_i;
    end
    if (wr_en_o) begin
      fw_valid_d = 1'b1;
      fw_addr_d  = wr_addr_o;
      fw_data_d  = wr_data_o;
    end
    if (flush_i) fw_valid_d = 1'b0;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      b_valid_q  <= 1'b0;
      fw_valid_q <= 1'b0;
      state_q    <= DRAW_STATE_RESET;
    end else begin
      b_valid_q  <= b_valid_d;
      fw_valid_q <= fw_valid_d;
      if (take_in && !in_prim) state_q <= draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
    end
  end

  always_ff @(posedge clk_i) begin
    b_frag_q  <= b_frag_d ^ frag_beat_t'(fault_flip_i);
    fw_addr_q <= fw_addr_d;
    fw_data_q <= fw_data_d;
  end

  assign valid_o = b_valid_q && pass;
  assign beat_o  = b_frag_q;
  assign pass_o  = b_done && b_prim && pass;
  assign fail_o  = b_done && b_prim && !pass;
  assign busy_o  = b_valid_q;

  // A clear (flush_i) and fragments never overlap: the clear rewrites the buffer under them.
  always_ff @(posedge clk_i) begin
    assert (!(flush_i && (b_valid_q || take_in)))
      else $error("rs_depth: a clear overlaps a fragment in the depth test");
  end

  // The token's fields that are other units', and what the test does not read of a fragment.
  // A lint sink, not traced: with neither reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_state;
  assign unused_state = ^{state_q, frag_i, b_frag.tri_id};
  /* verilator tracing_on */

  // Cover points: each depth function passing and failing, and the test off.
  c_never_pass: cover property (@(posedge clk_i) disable iff (!rst_ni)
      pass_o && state_q.depth_test && state_q.depth_func == DepthNever);
  c_never_fail: cover property (@(posedge clk_i) disable iff (!rst_ni)
      fail_o && state_q.depth_test && state_q.depth_func == DepthNever);
  c_less_pass: cover property (@(posedge clk_i) disable iff (!rst_ni)
      pass_o && state_q.depth_test && state_q.depth_func == DepthLess);
  c_less_fail: cover property (@(posedge clk_i) disable iff (!rst_ni)
      fail_o && state_q.depth_test && state_q.depth_func == DepthLess);
  c_equal_pass: cover property (@(posedge clk_i) disable iff (!rst_ni)
      pass_o && state_q.depth_test && state_q.depth_func == DepthEqual);
  c_equal_fail: cover property (@(posedge clk_i) disable iff (!rst_ni)
      fail_o && state_q.depth_test && state_q.depth_func == DepthEqual);
  c_lequal_pass: cover property (@(posedge clk_i) disable iff (!rst_ni)
      pass_o && state_q.depth_test && state_q.depth_func == DepthLequal);
  c_lequal_fail: cover property (@(posedge clk_i) disable iff (!rst_ni)
      fail_o && state_q.depth_test && state_q.depth_func == DepthLequal);
  c_greater_pass: cover property (@(posedge clk_i) disable iff (!rst_ni)
      pass_o && state_q.depth_test && state_q.depth_func == DepthGreater);
  c_greater_fail: cover property (@(posedge clk_i) disable iff (!rst_ni)
      fail_o && state_q.depth_test && state_q.depth_func == DepthGreater);
  c_notequal_pass: cover property (@(posedge clk_i) disable iff (!rst_ni)
      pass_o && state_q.depth_test && state_q.depth_func == DepthNotequal);
  c_notequal_fail: cover property (@(posedge clk_i) disable iff (!rst_ni)
      fail_o && state_q.depth_test && state_q.depth_func == DepthNotequal);
  c_gequal_pass: cover property (@(posedge clk_i) disable iff (!rst_ni)
      pass_o && state_q.depth_test && state_q.depth_func == DepthGequal);
  c_gequal_fail: cover property (@(posedge clk_i) disable iff (!rst_ni)
      fail_o && state_q.depth_test && state_q.depth_func == DepthGequal);
  c_always_pass: cover property (@(posedge clk_i) disable iff (!rst_ni)
      pass_o && state_q.depth_test && state_q.depth_func == DepthAlways);
  c_always_fail: cover property (@(posedge clk_i) disable iff (!rst_ni)
      fail_o && state_q.depth_test && state_q.depth_func == DepthAlways);
  c_test_off: cover property (@(posedge clk_i) disable iff (!rst_ni) pass_o && !state_q.depth_test);

endmodule
