// rs_stream_reg: one register stage on a valid/ready stream, full throughput.
//
// A new beat is taken whenever the register is empty or its beat leaves in the
// same cycle, so a chain of these moves one beat per clock with no bubbles.
// ready_o depends combinationally on ready_i (it is not a spill register).
module rs_stream_reg #(
  parameter type data_t = logic
) (
  input  logic  clk_i,
  input  logic  rst_ni,
  input  logic  valid_i,   // beat offered; holds with data_i until taken
  output logic  ready_o,   // beat taken when valid_i && ready_o
  input  data_t data_i,
  output logic  valid_o,   // registered beat offered downstream
  input  logic  ready_i,
  output data_t data_o
);

  logic  valid_q, valid_d;
  data_t data_q;

  assign ready_o = !valid_q || ready_i;

  assign valid_d = ready_o ? valid_i : valid_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) valid_q <= 1'b0;
    else         valid_q <= valid_d;
  end

  // Loaded only with a beat (a data register with an enable).
  always_ff @(posedge clk_i) begin
    if (ready_o && valid_i) data_q <= data_i;
  end

  assign valid_o = valid_q;
  assign data_o  = data_q;

  // A beat offered and not taken is offered again, unchanged, in the next clock: the register
  // neither drops nor replaces a waiting beat. (The copy is loaded, and compared, only in the
  // clocks a beat waits.)
  logic  held_q;
  data_t held_data_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) held_q <= 1'b0;
    else         held_q <= valid_q && !ready_i;
  end
  always_ff @(posedge clk_i) begin
    if (valid_q && !ready_i) held_data_q <= data_q;
    if (held_q) begin  // reset low
      assert (valid_q && data_q == held_data_q)
        else $error("rs_stream_reg: a waiting beat was dropped or replaced");
    end
  end

endmodule
