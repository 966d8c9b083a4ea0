// rs_depth: the depth test (LESS) against the 24-bit depth buffer.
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
module rs_depth
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic                       clk_i,
  input  logic                       rst_ni,
  input  cfg_t                       cfg_i,
  input  logic                       valid_i,
  output logic                       ready_o,
  input  frag_t                      frag_i,
  output logic                       valid_o,    // a fragment that passed
  input  logic                       ready_i,
  output frag_t                      frag_o,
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
  input  logic                       flush_i,    // the buffer was written elsewhere (clear): forget the last write
  output logic                       pass_o,     // a fragment passed this clock
  output logic                       fail_o,     // a fragment failed this clock
  output logic                       busy_o
);

  if (ATTR_GROUP[ATTR_Z] != AttrDepth || ATTR_OUT_BITS[ATTR_Z] != DEPTH_BITS) begin : g_bad_z
    $fatal(1, "rs_depth: attribute ATTR_Z must be AttrDepth with DEPTH_BITS (%0d) output bits", DEPTH_BITS);
  end

  logic                    b_valid_q, b_valid_d;
  frag_t                   b_frag_q, b_frag_d;
  logic                    fw_valid_q, fw_valid_d;  // the last write, for forwarding
  logic [FB_ADDR_BITS-1:0] fw_addr_q, fw_addr_d;
  logic [DEPTH_BITS-1:0]   fw_data_q, fw_data_d;

  logic [FB_ADDR_BITS-1:0] b_addr;
  logic [DEPTH_BITS-1:0]   stored;
  logic [DEPTH_BITS-1:0]   b_z;
  logic                    written, pass, b_done, take_in;

  assign b_addr  = {b_frag_q.y, b_frag_q.x};
  assign b_z     = DEPTH_BITS'(b_frag_q.attr[ATTR_Z]);
  assign written = rd_flags_i[tile_bit(b_addr)];
  assign stored  = fw_valid_q && fw_addr_q == b_addr ? fw_data_q : written ? rd_data_i : clear_depth_i;
  assign pass    = !cfg_i.depth_test || b_z < stored;
  assign b_done  = b_valid_q && (!pass || ready_i);
  assign ready_o = !b_valid_q || b_done;
  assign take_in = valid_i && ready_o;

  assign rd_en_o    = take_in;
  assign rd_addr_o  = {frag_i.y, frag_i.x};
  assign wr_en_o    = b_done && pass && cfg_i.depth_write;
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
      if (valid_i) b_frag_d = frag_i;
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
    end else begin
      b_valid_q  <= b_valid_d;
      fw_valid_q <= fw_valid_d;
    end
  end

  always_ff @(posedge clk_i) begin
    b_frag_q  <= b_frag_d;
    fw_addr_q <= fw_addr_d;
    fw_data_q <= fw_data_d;
  end

  assign valid_o = b_valid_q && pass;
  assign frag_o  = b_frag_q;
  assign pass_o  = b_done && pass;
  assign fail_o  = b_done && !pass;
  assign busy_o  = b_valid_q;

endmodule
