// rs_color_write: writes the RGBA8 of each passing fragment to the colour buffer.
//
// One write per clock into a memory with a free write port, unless stall_i
// holds it off (the memory port is busy elsewhere; the harness uses it to
// apply back-pressure to the whole pipeline). The draw's color_write enables
// the channels: a byte-write mask (wr_mask_o) on the colour memory, and a
// "written since the clear" flag per channel and pixel (wr_flags_o: channel
// c's bit-write mask in bits c CLEAR_WORD_BITS and up of the tile's colour
// flag word), so that a channel not written since the clear reads as the
// clear colour's, whatever the pixel's other channels had. A draw with no
// channel enabled writes nothing. A state token needs no memory port: it is
// taken at once, stall or not, and sets the enables of the fragments behind it.
module rs_color_write
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic                                      clk_i,
  input  logic                                      rst_ni,
  input  logic                                      stall_i,
  input  logic                                      valid_i,
  output logic                                      ready_o,
  input  frag_beat_t                                beat_i,
  output logic                                      wr_en_o,
  output logic [FB_ADDR_BITS-1:0]                   wr_addr_o,
  output logic [4*COLOR_BITS-1:0]                   wr_data_o,   // R in bits 7:0, A in bits 31:24
  output logic [4*COLOR_BITS-1:0]                   wr_mask_o,   // the enabled channels' bits
  output logic [COLOR_CHANNELS*CLEAR_WORD_BITS-1:0] wr_flags_o
);

  // The colour rows, by name: RGBA8 in the 32-bit word.
  if (ATTR_GROUP[ATTR_R] != AttrColor || ATTR_GROUP[ATTR_G] != AttrColor
      || ATTR_GROUP[ATTR_B] != AttrColor || ATTR_GROUP[ATTR_A] != AttrColor
      || ATTR_OUT_BITS[ATTR_R] != COLOR_BITS || ATTR_OUT_BITS[ATTR_G] != COLOR_BITS
      || ATTR_OUT_BITS[ATTR_B] != COLOR_BITS || ATTR_OUT_BITS[ATTR_A] != COLOR_BITS
      || 4 * COLOR_BITS != 32 || COLOR_CHANNELS != 4) begin : g_bad_color
    $fatal(1, "rs_color_write: ATTR_R, ATTR_G, ATTR_B, ATTR_A must be AttrColor ",
           "with COLOR_BITS (%0d) %s", COLOR_BITS, "output bits, four channels in 32");
  end

  logic [COLOR_CHANNELS-1:0] en_q;  // the draw's channels
  frag_t                     frag_i;
  logic                      in_prim;
  draw_state_t               in_state;
  assign in_state = draw_state_t'(beat_i.body[$bits(draw_state_t)-1:0]);
  assign frag_i  = frag_t'(beat_i.body[$bits(frag_t)-1:0]);
  assign in_prim = beat_i.kind == BeatPrim;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)                 en_q <= DRAW_STATE_RESET.color_write;
    else if (valid_i && !in_prim) en_q <= in_state.color_write;
  end

  assign ready_o   = !in_prim || !stall_i;
  assign wr_en_o   = valid_i && in_prim && !stall_i && |en_q;
  assign wr_addr_o = {frag_i.y, frag_i.x};
  assign wr_data_o = {COLOR_BITS'(frag_i.attr[ATTR_A]), COLOR_BITS'(frag_i.attr[ATTR_B]),
                      COLOR_BITS'(frag_i.attr[ATTR_G]), COLOR_BITS'(frag_i.attr[ATTR_R])};
  always_comb begin
    for (int c = 0; c < COLOR_CHANNELS; c++) begin
      wr_mask_o[c*COLOR_BITS +: COLOR_BITS]            = {COLOR_BITS{en_q[c]}};
      wr_flags_o[c*CLEAR_WORD_BITS +: CLEAR_WORD_BITS] = en_q[c] ? tile_mask(wr_addr_o) : '0;
    end
  end

  // The triangle id and every other attribute are not written; the colour
  // elements are zero above COLOR_BITS; a token's other fields are not this
  // unit's. A lint sink, not traced: with neither reader nor trace the
  // simulator drops it.
  /* verilator tracing_off */
  logic unused_frag;
  assign unused_frag = ^{frag_i.tri_id, frag_i.attr, in_state};
  /* verilator tracing_on */

endmodule
