// Where a run record comes from. Every record of `norm experiment` carries
// digests of the build of norm that ran it, of the norm base, of the
// scenario's files and of the whole sweep's settings, and its place in the
// sweep (run i of n, shard k of m), so that `norm experiment merge` joins
// only the shards of one sweep, each whole and once (experiment/merge.h).
//
// Digests are 64-bit, printed as 16 hex digits: they tell files apart, they
// are not a defence against someone forging a record.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace norm::rt {
struct Network;
}
namespace norm::sim {
struct Scenario;
}

namespace norm::exp {

struct Provenance {
  std::string build;     // digest of the norm executable that ran the sweep
  std::string norms;     // digest of the compiled norm base
  std::string scenario;  // digest of the scenario's files
  std::string sweep;     // digest of the sweep: every scenario, system, seed and option
  std::size_t run = 0, runs = 0;      // this run's index in the whole sweep (0-based); the sweep's size
  std::size_t shard = 1, shards = 1;  // K of N (1-based): the part of the sweep that ran it
  bool known() const { return !build.empty(); }
};

// Incremental 64-bit digest (a multiply-rotate mix over 8-byte words).
class Digest {
 public:
  Digest& add(std::string_view bytes);
  Digest& add(std::uint64_t v);
  Digest& add(double v);  // its bits (+0 and -0 differ; NaNs as they come)
  std::uint64_t value() const;
  std::string hex() const;  // 16 lower-case hex digits

 private:
  void word(std::uint64_t w);
  std::uint64_t h_ = 0x243f6a8885a308d3ull;
  std::uint64_t n_ = 0;
};

// Of the running executable's bytes (/proc/self/exe), computed once;
// "unreadable" when the file cannot be read.
const std::string& build_digest();
// Of the compiled network (its .normc form) with every source location's
// file reduced to its name, so that `norms/a.norm` and `/abs/norms/a.norm`
// agree while any change to the base does not.
std::string norms_digest(const rt::Network& net);
// Of the contents of the scenario's files (Scenario::sources) and of its
// walls and people. `error` names a file that cannot be read any more.
std::string scenario_digest(const sim::Scenario& sc, std::string& error);

}  // namespace norm::exp
