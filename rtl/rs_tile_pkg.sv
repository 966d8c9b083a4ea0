// rs_tile_pkg: where a pixel's "written since the clear" flag lives.
//
// The flag memories hold one word per tile of CLEAR_TILE_DIM x CLEAR_TILE_DIM
// pixels (rs_pkg, from rs_formats.def). A frame-buffer address {y, x} splits
// into the tile's word address {y / DIM, x / DIM} and the pixel's bit in that
// word {y % DIM, x % DIM}: bit (y % DIM) * DIM + x % DIM.
package rs_tile_pkg;
  import rs_pkg::*;

  // The flag word of the tile holding pixel address addr.
  function automatic logic [CLEAR_ADDR_BITS-1:0] tile_word(input logic [FB_ADDR_BITS-1:0] addr);
    return {addr[FB_ADDR_BITS-1:FB_DIM_BITS+CLEAR_TILE_BITS], addr[FB_DIM_BITS-1:CLEAR_TILE_BITS]};
  endfunction

  // The pixel's bit in that word.
  function automatic logic [CLEAR_PIX_BITS-1:0] tile_bit(input logic [FB_ADDR_BITS-1:0] addr);
    return {addr[FB_DIM_BITS+CLEAR_TILE_BITS-1:FB_DIM_BITS], addr[CLEAR_TILE_BITS-1:0]};
  endfunction

  // The bit-write mask of that bit alone.
  function automatic logic [CLEAR_WORD_BITS-1:0] tile_mask(input logic [FB_ADDR_BITS-1:0] addr);
    return CLEAR_WORD_BITS'(1) << tile_bit(addr);
  endfunction

endpackage
