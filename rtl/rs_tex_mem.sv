// rs_tex_mem: rs_tex_sample's texel memory, TEX_BANKS banks of
// 2^TEX_BANK_ADDR_BITS RGBA8 words, synchronous (rs_ram: a read port and a
// write port each). Bank b holds the texels (x, y) with (x & 1) | (y & 1) << 1
// = b (rs_formats.def has the word of each); the host writes one texel a
// clock at address {word, bank}. A bank's read data comes the clock after its
// read enable and holds until its next read. BANK_ADDR_BITS below
// TEX_BANK_ADDR_BITS makes smaller banks (a bench's): a word is taken modulo
// 2^BANK_ADDR_BITS, as the model's TexMemory of that size takes it.
module rs_tex_mem
  import rs_pkg::*;
#(
  parameter int unsigned BANK_ADDR_BITS = TEX_BANK_ADDR_BITS  // words per bank: 2^BANK_ADDR_BITS
) (
  input  logic                          clk_i,
  input  logic                          wr_en_i,    // host write: bank addr[1:0], word addr >> 2
  input  logic [TEX_MEM_ADDR_BITS-1:0]  wr_addr_i,
  input  rgba8_t                        wr_data_i,
  input  logic [TEX_BANKS-1:0]          rd_en_i,    // a read of each bank
  input  logic [TEX_BANKS-1:0][TEX_BANK_ADDR_BITS-1:0] rd_word_i,
  output logic [TEX_BANKS-1:0][TEX_TEXEL_BITS-1:0]     rd_data_o  // the clock after rd_en_i
);

  if (BANK_ADDR_BITS < 1 || BANK_ADDR_BITS > TEX_BANK_ADDR_BITS) begin : g_bad_bank_bits
    $fatal(1, "rs_tex_mem: BANK_ADDR_BITS (%0d) must be 1 to TEX_BANK_ADDR_BITS (%0d)",
           BANK_ADDR_BITS, TEX_BANK_ADDR_BITS);
  end

  for (genvar b = 0; b < TEX_BANKS; b++) begin : g_bank
    rs_ram #(
      .WIDTH    (TEX_TEXEL_BITS),
      .ADDR_BITS(BANK_ADDR_BITS)
    ) u_ram (
      .clk_i,
      .rd_en_i  (rd_en_i[b]),
      .rd_addr_i(rd_word_i[b][BANK_ADDR_BITS-1:0]),
      .rd_data_o(rd_data_o[b]),
      .wr_en_i  (wr_en_i && wr_addr_i[TEX_BANK_SEL_BITS-1:0] == TEX_BANK_SEL_BITS'(b)),
      .wr_addr_i(wr_addr_i[BANK_ADDR_BITS+TEX_BANK_SEL_BITS-1:TEX_BANK_SEL_BITS]),
      .wr_data_i(wr_data_i)
    );
  end

  // The word bits above a smaller bank's (none at the full size).
  logic unused_high_bits;
  always_comb begin
    unused_high_bits = ^wr_addr_i;
    for (int unsigned b = 0; b < TEX_BANKS; b++) unused_high_bits ^= ^rd_word_i[b];
  end

endmodule
