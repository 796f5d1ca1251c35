// norm_front_end OPS: the front end of norm_check_bench's generated base of
// OPS operators (parse, check and lower, then everything freed), run three
// times with no clock read; only the third run is inside measured_run(), so
// that instruction and cache counts see the heap as the benchmark's
// repeated iterations do, not fresh pages (the pattern's leading `*`
// matches the anonymous namespace):
//
//   valgrind --tool=callgrind --cache-sim=yes --LL=33554432,16,64
//     --collect-atstart=no --toggle-collect='*measured_run*' build/bench/norm_front_end 10000
//
// Prints what the run built (productions, network nodes, symbols), so that
// two builds can be seen to do the same work.
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/generate.h"
#include "compiler/rete/lower.h"
#include "compiler/sema/compile.h"
#include "runtime/network.h"

namespace {

struct Built {
  std::size_t productions = 0, nodes = 0, symbols = 0;
};

__attribute__((noinline)) Built front_end(const std::string& text) {
  norm::SourceManager sm;
  norm::DiagnosticBag diags;
  auto p = norm::compile_source("bench.norm", text, sm, diags);
  if (!p) {
    std::fprintf(stderr, "norm_front_end: the generated base does not check\n");
    std::exit(1);
  }
  norm::rt::Network net = norm::lower(*p, &sm);
  return {net.productions.size(), net.nodes.size(), net.symbols.size()};
}

__attribute__((noinline)) Built measured_run(const std::string& text) { return front_end(text); }

}  // namespace

int main(int argc, char** argv) {
  char* end = nullptr;
  long ops = argc == 2 ? std::strtol(argv[1], &end, 10) : 0;
  if (ops < 1 || ops > 1000000 || *end) {
    std::fprintf(stderr, "usage: norm_front_end OPERATORS (1 to 1000000)\n");
    return 2;
  }
  // As norm_check_bench: freed memory stays in the process.
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  const std::string text = norm::bench::generate_base({static_cast<int>(ops), 10, 8, 6, 1});
  front_end(text);
  front_end(text);
  Built b = measured_run(text);
  std::printf("%zu bytes of text, %zu productions, %zu network nodes, %zu symbols\n", text.size(),
              b.productions, b.nodes, b.symbols);
  return 0;
}
