// Uses every accessor the generator writes for the tagged union of
// union_test.def, so that `verilator --lint-only -Wall` checks them.
module union_lint_top
  import rs_pkg::*;
(
  input  cmd_t     cmd_i,
  input  state_t   state_i,
  output prim_t    prim_o,
  output state_t   state_o,
  output cmd_t     cmd_o,
  output wrapped_t wrapped_o
);
  assign prim_o  = cmd_prim(cmd_i);
  assign state_o = cmd_state(cmd_i);
  assign cmd_o   = cmd_i.kind == CmdPrim ? cmd_from_prim(cmd_prim(cmd_i)) : cmd_from_state(state_i);
  assign wrapped_o = '{tag: 3'd1, cmd: cmd_o, tail: 5'd0};
endmodule
