// Generated norm bases for benchmarks: a schema of `enums` enum attributes
// and `numbers` numeric attributes, and `operators` operators with
// `conditions` conditions each, plus one preference per operator.
// Deterministic for a given seed.
#pragma once

#include <cstdint>
#include <string>

namespace norm::bench {

struct BaseShape {
  int operators = 1000;
  int conditions = 10;  // per operator, at least 4
  int enums = 8;
  int numbers = 6;
  std::uint64_t seed = 1;
};

std::string generate_base(const BaseShape& shape);

}  // namespace norm::bench
