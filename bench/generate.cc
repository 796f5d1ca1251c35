#include "bench/generate.h"

#include <fmt/format.h>

namespace norm::bench {
namespace {

struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

}  // namespace

std::string generate_base(const BaseShape& shape) {
  Rng rng{shape.seed * 0x9E3779B97F4A7C15ull + 1};
  const int values = 6;
  std::string out = fmt::format("norm generated \"{} operators x {} conditions\"\n", shape.operators,
                                shape.conditions);
  for (int e = 0; e < shape.enums; ++e) {
    out += fmt::format("enum kind{} {{", e);
    for (int v = 0; v < values; ++v) out += fmt::format(" v{}", v);
    out += " }\n";
  }
  out += "input env {";
  for (int e = 0; e < shape.enums; ++e) out += fmt::format(" ^e{} kind{}", e, e);
  out += " }\ninput agent multiple { ^target bool unique ^kind kind0";
  for (int n = 0; n < shape.numbers; ++n) out += fmt::format(" ^n{} length", n);
  out += " }\noutput { ^max-speed speed = 1.0 m/s }\n";
  out += "behavior slow { ^max-speed 0.4 m/s }\nbehavior fast { ^max-speed 1.0 m/s }\n";
  for (int o = 0; o < shape.operators; ++o) {
    out += fmt::format("operator op{} \"generated\"\n  (state ^env <e>)\n  (state ^agent <a>)\n  (<a> ^target true)\n", o);
    for (int c = 3; c < shape.conditions; ++c) {
      switch (rng.below(5)) {
        case 0:
          out += fmt::format("  (<e> ^e{} v{})\n", rng.below(shape.enums), rng.below(values));
          break;
        case 1:
          out += fmt::format("  (<e> ^e{} << v{} v{} >>)\n", rng.below(shape.enums),
                             rng.below(values), rng.below(values));
          break;
        case 2:
          out += fmt::format("  (<a> ^n{} > {}.{} m)\n", rng.below(shape.numbers), rng.below(8),
                             rng.below(10));
          break;
        case 3:
          out += fmt::format("  (<a> ^n{} {{ >= {} m < {} m }})\n", rng.below(shape.numbers),
                             rng.below(4), 4 + rng.below(4));
          break;
        default:
          out += fmt::format("  -(<a> ^kind v{})\n", rng.below(values));
          break;
      }
    }
    out += o % 2 ? "--> slow\n" : "--> fast (^max-speed 0.8 m/s)\n";
  }
  for (int o = 1; o < shape.operators; ++o)
    out += fmt::format("prefer op{} > op{}\n", o, rng.below(o));
  return out;
}

}  // namespace norm::bench
