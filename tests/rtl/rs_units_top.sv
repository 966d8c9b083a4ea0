// rs_units_top: every RTL unit side by side, for the unit benches.
//
// One verilated model serves all unit benches (tests/rtl/*_test.cpp): each unit has its own
// ports, named with a prefix per unit (its role), and only clk_i and rst_ni are shared. A bench
// drives one unit and leaves the others idle. Every width is a constant of rs_formats.def, the
// one the real unit takes (its parameter defaults), or a width the bench chooses (user bits).
//
// The units are not listed here: each is a file of tests/rtl/units/ (a unit, or a family of
// instances such as the dividers, under the prefixes its header comment describes), found there
// by tests/rtl/CMakeLists.txt, which writes the list of them, sorted by name, into the build
// folder (rs_units_list.svh, one `include a file). The list is included twice: in the port list
// with RS_BENCH_PORTS defined, where a file gives its ports, each line starting with a comma;
// then in the body without it, where the file gives its instances, clock gates and stream
// checks. A new unit's bench is then its own files only: units/PREFIX.svh and its
// tests/rtl/NAME_test.cpp, both found by glob.
//
// Units() (bench_common.cpp) holds every unit's handshake inputs low, and the inputs a file
// declares with `RS_IN_LOW: the lines that set them are generated from the same files (the
// macros `RS_SINK, `RS_SOURCE, `RS_DIV_PORTS, `RS_QDIV_PORTS and `RS_IN_LOW in their port
// sections; units_idle.cmake), so a handshake input is declared through these macros only.
//
// The units that take draws' state tokens (rs_clipper, rs_cull, rs_span, rs_interp, rs_depth,
// rs_color_write) have their union streams here (clip_beat_t .. frag_beat_t): a bench sends a
// token to set a unit's draw state and takes it back out.
//
// rs_stream_check watches both streams of every unit (u_check_<prefix>_in, _out): a bench that
// breaks the valid/ready rule on an input, or a unit that breaks it on an output, fails an
// assertion. rs_clipper, rs_viewport, rs_cull, rs_setup, rs_recip and rs_qdiv are clocked as
// rs_core clocks its geometry units, through a clock gate enabled by their active_o, so that
// every bench, with its stalls, also shows that nothing would have changed in a clock their
// active_o leaves out; their outputs (registers behind the gate) are compared after the clocks
// their gate ran in (src_en_i, as in rs_core).

// The handshake of a stream into the unit of prefix P, and of one out of it.
`define RS_SINK(P)   input  logic P``_valid_i, output logic P``_ready_o
`define RS_SOURCE(P) output logic P``_valid_o, input  logic P``_ready_i

// An input that must start low (a write enable, a request that is not a stream's valid): Units()
// sets it to 0 before reset, as it does every valid_i and ready_i.
`define RS_IN_LOW(NAME) input logic NAME

// rs_stream_check on a stream into P (its data DATA) and on one out of it (EN: its src_en_i).
`define RS_CHECK(NAME, VALID, READY, DATA, EN) \
  rs_stream_check #(.data_t(logic [$bits(DATA)-1:0])) u_check_``NAME ( \
    .clk_i, .rst_ni, .valid_i(VALID), .ready_i(READY), .data_i(DATA), .src_en_i(EN))
`define RS_CHECK_IN(P, DATA)      `RS_CHECK(P``_in, P``_valid_i, P``_ready_o, DATA, 1'b1)
`define RS_CHECK_OUT(P, DATA, EN) `RS_CHECK(P``_out, P``_valid_o, P``_ready_i, DATA, EN)

// A divider's ports: a NW-bit signed dividend and a DW-bit divisor in; a signed quotient of
// QW magnitude bits, the remainder and the overflow flag out (rs_qdiv: busy and active too).
`define RS_DIV_PORTS(P, NW, DW, QW) \
  `RS_SINK(P), input logic signed [NW-1:0] P``_num_i, input logic [DW-1:0] P``_den_i, \
  `RS_SOURCE(P), output logic signed [QW:0] P``_quo_o, output logic [DW-1:0] P``_rem_o, \
  output logic P``_ovf_o
`define RS_QDIV_PORTS(P, NW, DW, QW) \
  `RS_DIV_PORTS(P, NW, DW, QW), output logic P``_busy_o, output logic P``_active_o

// rs_divider (ST quotient bits a clock) and rs_qdiv (behind its clock gate) at the widths of
// their ports, with the checks of their streams (operands and results each checked as a beat).
`define RS_DIV_PARAMS(P) \
  .NUM_W($bits(P``_num_i)), .DEN_W($bits(P``_den_i)), .QUO_W($bits(P``_quo_o) - 1)
`define RS_DIV_IO(P) \
  .valid_i(P``_valid_i), .ready_o(P``_ready_o), .num_i(P``_num_i), .den_i(P``_den_i), \
  .valid_o(P``_valid_o), .ready_i(P``_ready_i), \
  .quo_o(P``_quo_o), .rem_o(P``_rem_o), .ovf_o(P``_ovf_o)
`define RS_DIV_CHECKS(P, EN) \
  `RS_CHECK_IN(P, ({P``_num_i, P``_den_i})); \
  `RS_CHECK_OUT(P, ({P``_quo_o, P``_rem_o, P``_ovf_o}), EN)
`define RS_DIV(P, ST) \
  rs_divider #(`RS_DIV_PARAMS(P), .STEPS(ST)) u_``P (.clk_i, .rst_ni, `RS_DIV_IO(P)); \
  `RS_DIV_CHECKS(P, 1'b1)
// The user bits of rs_qdiv are exercised by rs_viewport and rs_setup, which carry their
// beats' other fields in them; here they are left at 0.
`define RS_QDIV(P) \
  logic P``_clk, unused_``P``_user; \
  rs_clock_gate u_``P``_cg (.clk_i, .rst_ni, .en_i(P``_active_o), .clk_o(P``_clk)); \
  rs_qdiv #(`RS_DIV_PARAMS(P)) u_``P ( \
    .clk_i(P``_clk), .rst_ni, `RS_DIV_IO(P), .user_i(1'b0), .user_o(unused_``P``_user), \
    .busy_o(P``_busy_o), .active_o(P``_active_o)); \
  `RS_DIV_CHECKS(P, 1'b1)

module rs_units_top
  import rs_pkg::*;
  import rs_tile_pkg::*;
(
  input  logic clk_i,
  input  logic rst_ni
`define RS_BENCH_PORTS
`include "rs_units_list.svh"
`undef RS_BENCH_PORTS
);

`include "rs_units_list.svh"

endmodule

`undef RS_SINK
`undef RS_SOURCE
`undef RS_IN_LOW
`undef RS_CHECK
`undef RS_CHECK_IN
`undef RS_CHECK_OUT
`undef RS_DIV_PORTS
`undef RS_QDIV_PORTS
`undef RS_DIV_PARAMS
`undef RS_DIV_IO
`undef RS_DIV_CHECKS
`undef RS_DIV
`undef RS_QDIV
