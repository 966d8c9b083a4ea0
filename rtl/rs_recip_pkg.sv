// rs_recip_pkg: the plan of rs_recip, shared by rs_recip and rs_qdiv.
//
// Constant functions of the parameters, evaluated at elaboration: how many
// Newton-Raphson iterations a RECIP_BITS result needs from a table of
// 2^TABLE_BITS entries, the widths each iteration computes with, the latency,
// and the table's entries. model/rs_recip.hpp has the same functions, formula
// for formula; the header of rs_recip.sv derives them and proves the bound.
package rs_recip_pkg;

  // TABLE_BITS limits, and the largest table the default picks.
  localparam int unsigned RecipMinTableBits = 2;
  localparam int unsigned RecipMaxTableBits = 12;
  localparam int unsigned RecipDefaultMaxTableBits = 10;

  // TABLE_BITS within its limits.
  function automatic bit recip_table_bits_ok(int unsigned k);
    return k >= RecipMinTableBits && k <= RecipMaxTableBits;
  endfunction

  // Fraction bits E of a table entry, x0 = T[i] / 2^E; its top bit is always set.
  function automatic int unsigned recip_entry_bits(int unsigned k);
    return k + 3;
  endfunction

  // Iterations N for RECIP_BITS rb from a table of 2^k entries: need(N) = rb + 1, need(j) =
  // ceil(need(j+1) / 2) + 1, until the table's eps0^2 < 2^-(2k+1) provides need(1).
  function automatic int unsigned recip_iters(int unsigned rb, int unsigned k);
    int unsigned n, it;
    n  = rb + 1;
    it = 1;
    while (n > 2 * k + 1) begin
      n = (n + 1) / 2 + 1;
      it++;
    end
    return it;
  endfunction

  // need(j): iteration j (1-based) needs eps_{j-1}^2 < 2^-need(j).
  function automatic int unsigned recip_need(int unsigned rb, int unsigned k, int unsigned j);
    int unsigned n;
    n = rb + 1;
    for (int unsigned i = recip_iters(rb, k); i > j; i--) n = (n + 1) / 2 + 1;
    return n;
  endfunction

  // Precision target b of iteration j < N: eps_j < 2^-b.
  function automatic int unsigned recip_target(int unsigned rb, int unsigned k, int unsigned j);
    return recip_need(rb, k, j) - 1;
  endfunction

  // Bits J of m (from its top) iteration j multiplies by: b + 5, or rb + 4 in the last.
  function automatic int unsigned recip_m_bits(int unsigned den_w, int unsigned rb, int unsigned k,
                                               int unsigned j);
    int unsigned want;
    want = j < recip_iters(rb, k) ? recip_target(rb, k, j) + 5 : rb + 4;
    return want < den_w ? want : den_w;
  endfunction

  // Fraction bits G of p = m x and of y = 2 - p in iteration j: b + 4, or rb + 3 in the last.
  function automatic int unsigned recip_p_bits(int unsigned rb, int unsigned k, int unsigned j);
    return j < recip_iters(rb, k) ? recip_target(rb, k, j) + 4 : rb + 3;
  endfunction

  // Fraction bits F of x_j: E for the table's x0, b + 4, rb for the result.
  function automatic int unsigned recip_x_bits(int unsigned rb, int unsigned k, int unsigned j);
    return j == 0 ? recip_entry_bits(k) : j < recip_iters(rb, k) ? recip_target(rb, k, j) + 4 : rb;
  endfunction

  // Bits of m carried after normalizing: what the table index and every iteration need.
  function automatic int unsigned recip_carry_m_bits(int unsigned den_w, int unsigned rb,
                                                     int unsigned k);
    int unsigned w;
    w = k + 1;
    for (int unsigned j = 1; j <= recip_iters(rb, k); j++) begin
      if (recip_m_bits(den_w, rb, k, j) > w) w = recip_m_bits(den_w, rb, k, j);
    end
    return w < den_w ? w : den_w;
  endfunction

  // Bits of shift_o: the shift is at most RECIP_BITS + DEN_W - 1.
  function automatic int unsigned recip_shift_bits(int unsigned den_w, int unsigned rb);
    return $clog2(rb + den_w);
  endfunction

  // Clocks from taking d to offering its reciprocal: normalize, table, two per iteration.
  function automatic int unsigned recip_latency(int unsigned rb, int unsigned k);
    return 2 * recip_iters(rb, k) + 2;
  endfunction

  // The default TABLE_BITS: the smallest table that needs no more iterations than
  // one of 2^RecipDefaultMaxTableBits entries.
  function automatic int unsigned recip_default_table_bits(int unsigned rb);
    int unsigned best, k;
    best = recip_iters(rb, RecipDefaultMaxTableBits);
    k    = RecipMinTableBits;
    while (recip_iters(rb, k) > best) k++;
    return k;
  endfunction

  // Entry i of the table of 2^k entries: 2^E / c rounded half up, c the centre of
  // [1 + i 2^-k, 1 + (i + 1) 2^-k), as one integer formula.
  function automatic longint unsigned recip_table_entry(int unsigned k, int unsigned i);
    longint unsigned den;
    den = (64'd1 << (k + 1)) + 64'(2 * i) + 64'd1;
    return ((64'd1 << (2 * k + 5)) + den) / (2 * den);
  endfunction

endpackage
