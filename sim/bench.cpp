// rastersim bench: performance figures, printed (never asserted in tests).
#include <iostream>

int bench_main(int, char**) {
  std::cout << "bench: not implemented yet\n";
  return 1;
}
