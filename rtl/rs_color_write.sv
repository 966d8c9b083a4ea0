// rs_color_write: writes the RGBA8 of each passing fragment to the colour buffer.
//
// One write per clock into a memory with a free write port, unless stall_i
// holds it off (the memory port is busy elsewhere; the harness uses it to
// apply back-pressure to the whole pipeline). The write sets the pixel's
// "written since the clear" flag with it: the bit-write mask wr_flags_o in
// the colour flag word of tile_word(wr_addr_o).
module rs_color_write
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic                       stall_i,
  input  logic                       valid_i,
  output logic                       ready_o,
  input  frag_t                      frag_i,
  output logic                       wr_en_o,
  output logic [FB_ADDR_BITS-1:0]    wr_addr_o,
  output logic [31:0]                wr_data_o,   // R in bits 7:0, A in bits 31:24
  output logic [CLEAR_WORD_BITS-1:0] wr_flags_o
);

  // The colour rows, by name: RGBA8 in the 32-bit word.
  if (ATTR_GROUP[ATTR_R] != AttrColor || ATTR_GROUP[ATTR_G] != AttrColor
      || ATTR_GROUP[ATTR_B] != AttrColor || ATTR_GROUP[ATTR_A] != AttrColor
      || ATTR_OUT_BITS[ATTR_R] != COLOR_BITS || ATTR_OUT_BITS[ATTR_G] != COLOR_BITS
      || ATTR_OUT_BITS[ATTR_B] != COLOR_BITS || ATTR_OUT_BITS[ATTR_A] != COLOR_BITS
      || 4 * COLOR_BITS != 32) begin : g_bad_color
    $fatal(1, "rs_color_write: ATTR_R, ATTR_G, ATTR_B, ATTR_A must be AttrColor with COLOR_BITS (%0d) %s",
           COLOR_BITS, "output bits, four in 32");
  end

  assign ready_o    = !stall_i;
  assign wr_en_o    = valid_i && !stall_i;
  assign wr_addr_o  = {frag_i.y, frag_i.x};
  assign wr_data_o  = {COLOR_BITS'(frag_i.attr[ATTR_A]), COLOR_BITS'(frag_i.attr[ATTR_B]),
                       COLOR_BITS'(frag_i.attr[ATTR_G]), COLOR_BITS'(frag_i.attr[ATTR_R])};
  assign wr_flags_o = tile_mask(wr_addr_o);

  // The triangle id and every other attribute are not written; the colour
  // elements are zero above COLOR_BITS. A lint sink, not traced: with neither
  // reader nor trace the simulator drops it.
  /* verilator tracing_off */
  logic unused_frag;
  assign unused_frag = ^{frag_i.tri_id, frag_i.attr};
  /* verilator tracing_on */

endmodule
