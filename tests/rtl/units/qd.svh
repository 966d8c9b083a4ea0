// qd_*: rs_qdiv, each behind its clock gate (rtl_recip_test)
//
//   qd_edge_*  as rs_setup_edges has it (one of its two dividends): NUM_W SETUP_EDGE_NUM_BITS,
//              DEN_W SETUP_EDGE_DEN_BITS, QUO_W SETUP_EDGE_QUO_BITS
//   qd_vp_*    as rs_viewport has it (one of its four dividends): VP_NUM_BITS, VP_DEN_BITS,
//              VP_QUO_BITS
//   qd_wide_*  at div_edge_'s widths (SETUP_NUM_BITS / AREA_BITS / SETUP_EDGE_QUO_BITS,
//              74 / 48 / 47 as its parameter defaults), on purpose wider than any user: the
//              only instance whose quotients overflow (the edge walkers' never do) and reach
//              -2^QUO_W, with its products (NUM_W + RECIP_BITS = 123 bits) near the model's 128
//
// One more instance is a line of ports (`RS_QDIV_PORTS with its widths) and a line of instance
// (`RS_QDIV: it takes its widths from the ports, and its checks).
`ifdef RS_BENCH_PORTS
  , `RS_QDIV_PORTS(qd_edge, SETUP_EDGE_NUM_BITS, SETUP_EDGE_DEN_BITS, SETUP_EDGE_QUO_BITS)
  , `RS_QDIV_PORTS(qd_vp, VP_NUM_BITS, VP_DEN_BITS, VP_QUO_BITS)
  , `RS_QDIV_PORTS(qd_wide, SETUP_NUM_BITS, AREA_BITS, SETUP_EDGE_QUO_BITS)
`else
  `RS_QDIV(qd_edge);
  `RS_QDIV(qd_vp);
  `RS_QDIV(qd_wide);
`endif
