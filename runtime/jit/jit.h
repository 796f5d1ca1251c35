// Optional native code for a network (LLVM ORC, built with NORM_ENABLE_JIT):
// each alpha memory's constant tests compiled into one function with the
// constants folded in, and each join node's variable tests into another
// with the token walk unrolled (levels and field offsets fixed), so that
// neither walks test lists. Bit-identical to the interpreter (Rete
// alpha_passes, join_passes): an alpha memory with an ordered comparison of
// strings (which needs their text) stays interpreted, and a join that meets
// one at run time hands that call back to the interpreter.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "norm/value.h"

namespace norm::rt {

struct Network;

class Jit {
 public:
  using AlphaFn = bool (*)(const Val*);
  // (elements, tokens, parent token, new element): 0 fails, 1 passes,
  // 2 the interpreter must decide (ordered strings).
  using JoinFn = std::uint8_t (*)(const void*, const void*, std::uint32_t, std::uint32_t);

  // nullptr and `error` set when this build has no JIT or LLVM fails.
  static std::unique_ptr<Jit> compile(const Network& net, std::string& error);
  ~Jit();

  // By alpha memory; null where the interpreter keeps the job.
  const std::vector<AlphaFn>& alpha() const { return alpha_; }
  const std::vector<JoinFn>& joins() const {
    return joins_;
  }  // by node; null: no tests or interpreted
  double compile_ms() const { return compile_ms_; }
  std::size_t compiled() const;        // alpha memories with native code
  std::size_t compiled_joins() const;  // join nodes with native code

 private:
  Jit() = default;
  struct Engine;
  std::unique_ptr<Engine> engine_;  // owns the code
  std::vector<AlphaFn> alpha_;
  std::vector<JoinFn> joins_;
  double compile_ms_ = 0;
};

// Whether this build has the JIT (NORM_ENABLE_JIT and LLVM found).
bool jit_available();

}  // namespace norm::rt
