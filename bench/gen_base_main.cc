// norm_gen_base OPERATORS [CONDITIONS] [SEED] > base.norm: writes a generated
// norm base (the one the benchmarks use) for timing `norm check` by hand.
#include <fmt/format.h>

#include <cstdlib>

#include "bench/generate.h"

int main(int argc, char** argv) {
  norm::bench::BaseShape shape;
  if (argc > 1) shape.operators = std::atoi(argv[1]);
  if (argc > 2) shape.conditions = std::atoi(argv[2]);
  if (argc > 3) shape.seed = static_cast<std::uint64_t>(std::atoll(argv[3]));
  if (shape.operators < 1 || shape.conditions < 4) {
    fmt::print(stderr, "usage: norm_gen_base OPERATORS [CONDITIONS>=4] [SEED]\n");
    return 2;
  }
  fmt::print("{}", norm::bench::generate_base(shape));
}
