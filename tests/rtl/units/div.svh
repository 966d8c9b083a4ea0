// div_*: rs_divider, one instance per width its users gave it (rtl_divider_test)
//
//   div_edge_*  SETUP_NUM_BITS / AREA_BITS / SETUP_EDGE_QUO_BITS, 4 bits a clock
//   div_attr_*  SETUP_NUM_BITS / AREA_BITS / SETUP_ATTR_QUO_BITS, 6 bits a clock
//   div_vp_*    VP_NUM_BITS / VP_DEN_BITS / VP_QUO_BITS, 4 bits a clock
//
// The widths rs_setup's and rs_viewport's sequential versions gave it, its widest cases;
// rs_formats.def keeps them for this bench: the clipper, its one user now, divides at narrower
// ones, through rtl_clipper_test. One more instance is a line of ports (`RS_DIV_PORTS with its
// widths) and a line of instance (`RS_DIV: it takes its widths from the ports, and its checks).
`ifdef RS_BENCH_PORTS
  , `RS_DIV_PORTS(div_edge, SETUP_NUM_BITS, AREA_BITS, SETUP_EDGE_QUO_BITS)
  , `RS_DIV_PORTS(div_attr, SETUP_NUM_BITS, AREA_BITS, SETUP_ATTR_QUO_BITS)
  , `RS_DIV_PORTS(div_vp, VP_NUM_BITS, VP_DEN_BITS, VP_QUO_BITS)
`else
  `RS_DIV(div_edge, SETUP_EDGE_DIV_STEPS);
  `RS_DIV(div_attr, SETUP_ATTR_DIV_STEPS);
  `RS_DIV(div_vp, VP_DIV_STEPS);
`endif
