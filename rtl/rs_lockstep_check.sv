// rs_lockstep_check: N copies of a pipelined unit, fed the same valid and
// ready, must move in lockstep (rs_viewport's and rs_setup_edges' dividers,
// of which copy 0's handshake stands for all): a copy whose input ready or
// output valid differs from copy 0's would lose or repeat a result. Checked
// every clock out of reset; the message names UNIT.
module rs_lockstep_check #(
  parameter int unsigned N    = 2,
  parameter string       UNIT = "rs_lockstep_check"
) (
  input logic         clk_i,
  input logic         rst_ni,
  input logic [N-1:0] in_ready_i,  // bit i: copy i's input ready
  input logic [N-1:0] out_valid_i  // bit i: copy i's output valid
);

  logic apart;
  assign apart = in_ready_i != {N{in_ready_i[0]}} || out_valid_i != {N{out_valid_i[0]}};

  always_ff @(posedge clk_i) begin
    if (rst_ni) begin
      assert (!apart) else $error("%s: the dividers are out of step", UNIT);
    end
  end

endmodule
