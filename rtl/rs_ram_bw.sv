// rs_ram_bw: rs_ram with a bit-write enable per data bit, as SRAM macros have.
//
// A write changes only the bits whose wr_mask_i bit is set; the others keep
// their contents (no read-modify-write: the macro's bit enables do it). The
// read port is rs_ram's: data one clock after rd_en_i, held until the next
// read, old contents when a read and a write of one address meet.
module rs_ram_bw #(
  parameter int unsigned WIDTH     = 64,
  parameter int unsigned ADDR_BITS = 18
) (
  input  logic                 clk_i,
  input  logic                 rd_en_i,
  input  logic [ADDR_BITS-1:0] rd_addr_i,
  output logic [WIDTH-1:0]     rd_data_o,  // valid the clock after rd_en_i
  input  logic                 wr_en_i,
  input  logic [ADDR_BITS-1:0] wr_addr_i,
  input  logic [WIDTH-1:0]     wr_data_i,
  input  logic [WIDTH-1:0]     wr_mask_i   // 1: write this bit
);

  logic [WIDTH-1:0] mem_q [2**ADDR_BITS];
  logic [WIDTH-1:0] rd_data_q;

  always_ff @(posedge clk_i) begin
    if (wr_en_i) mem_q[wr_addr_i] <= (mem_q[wr_addr_i] & ~wr_mask_i) | (wr_data_i & wr_mask_i);
    if (rd_en_i) rd_data_q <= mem_q[rd_addr_i];
  end

  assign rd_data_o = rd_data_q;

endmodule
