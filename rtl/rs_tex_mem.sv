// rs_tex_mem: rs_tex_sample's texel memory, TEX_BANKS banks of
// 2^TEX_BANK_ADDR_BITS RGBA8 words, synchronous (rs_ram: a read port and a
// write port each). Bank b holds the texels (x, y) with (x & 1) | (y & 1) << 1
// = b (rs_formats.def has the word of each); the host writes one texel a
// clock at address {word, bank}. A bank's read data comes the clock after its
// read enable and holds until its next read.
module rs_tex_mem
  import rs_pkg::*;
(
  input  logic                          clk_i,
  input  logic                          wr_en_i,    // host write: bank addr[1:0], word addr >> 2
  input  logic [TEX_MEM_ADDR_BITS-1:0]  wr_addr_i,
  input  rgba8_t                        wr_data_i,
  input  logic [TEX_BANKS-1:0]          rd_en_i,    // a read of each bank
  input  logic [TEX_BANKS-1:0][TEX_BANK_ADDR_BITS-1:0] rd_word_i,
  output logic [TEX_BANKS-1:0][TEX_TEXEL_BITS-1:0]     rd_data_o  // the clock after rd_en_i
);

  for (genvar b = 0; b < TEX_BANKS; b++) begin : g_bank
    rs_ram #(
      .WIDTH    (TEX_TEXEL_BITS),
      .ADDR_BITS(TEX_BANK_ADDR_BITS)
    ) u_ram (
      .clk_i,
      .rd_en_i  (rd_en_i[b]),
      .rd_addr_i(rd_word_i[b]),
      .rd_data_o(rd_data_o[b]),
      .wr_en_i  (wr_en_i && wr_addr_i[TEX_BANK_SEL_BITS-1:0] == TEX_BANK_SEL_BITS'(b)),
      .wr_addr_i(wr_addr_i[TEX_MEM_ADDR_BITS-1:TEX_BANK_SEL_BITS]),
      .wr_data_i(wr_data_i)
    );
  end

endmodule
