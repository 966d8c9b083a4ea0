// rs_ram: a synchronous memory with one read and one write port.
//
// The read data appears one clock after the read is enabled and then holds
// until the next read. A read and a write of the same address in the same
// clock return the old contents (read first); the depth unit forwards around
// that case itself.
module rs_ram #(
  parameter int unsigned WIDTH     = 32,
  parameter int unsigned ADDR_BITS = 24
) (
  input  logic                 clk_i,
  input  logic                 rd_en_i,
  input  logic [ADDR_BITS-1:0] rd_addr_i,
  output logic [WIDTH-1:0]     rd_data_o,  // valid the clock after rd_en_i
  input  logic                 wr_en_i,
  input  logic [ADDR_BITS-1:0] wr_addr_i,
  input  logic [WIDTH-1:0]     wr_data_i
);

  logic [WIDTH-1:0] mem_q [2**ADDR_BITS];
  logic [WIDTH-1:0] rd_data_q;

  always_ff @(posedge clk_i) begin
    if (wr_en_i) mem_q[wr_addr_i] <= wr_data_i;
    if (rd_en_i) rd_data_q <= mem_q[rd_addr_i];
  end

  assign rd_data_o = rd_data_q;

endmodule
