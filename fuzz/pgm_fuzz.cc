// libFuzzer target over the map reader's PGM parser (P5 and P2), the code
// `occupancy:` maps run: what is accepted becomes walls, as the scenario
// reader does it. Errors are fine; crashes, sanitizer reports, hangs and
// out-of-memory are bugs. Seeds: small maps written by tools/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/limits.h"
#include "sim/occupancy.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  norm::sim::Pgm img;
  std::string error;
  // the product's cell limit would let one input take 16 M cells: a smaller
  // one keeps the fuzzer fast, the checks are the same
  if (!norm::sim::parse_pgm(bytes, img, error, 1 << 16)) return 0;
  std::vector<std::vector<bool>> occ(static_cast<std::size_t>(img.height),
                                     std::vector<bool>(static_cast<std::size_t>(img.width)));
  for (std::size_t r = 0; r < occ.size(); ++r)
    for (std::size_t c = 0; c < occ[r].size(); ++c) occ[r][c] = img.pixels[r * occ[r].size() + c] < img.maxval / 2;
  (void)norm::sim::grid_walls(occ, 0.05, {0, 0}, norm::sim::InputLimits::kWalls);
  return 0;
}
