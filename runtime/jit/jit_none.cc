// The JIT's stand-in when the build has no LLVM (NORM_ENABLE_JIT off).
#include "runtime/jit/jit.h"

namespace norm::rt {

struct Jit::Engine {};
Jit::~Jit() = default;
std::size_t Jit::compiled() const {
  return 0;
}
std::size_t Jit::compiled_joins() const {
  return 0;
}
bool jit_available() {
  return false;
}

std::unique_ptr<Jit> Jit::compile(const Network&, std::string& error) {
  error = "this build has no JIT (configure with -DNORM_ENABLE_JIT=ON and llvm-14-dev installed)";
  return nullptr;
}

}  // namespace norm::rt
