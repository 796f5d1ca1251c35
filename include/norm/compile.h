// Compiling .norm source into a network for the runtime (links the
// compiler: library norm_rete). A robot that ships `.normc` files needs
// only norm/agent.h and the runtime library.
#pragma once

#include <string>
#include <vector>

#include "norm/agent.h"

namespace norm::rt {

// nullptr, with every error rendered into `error` ("file:line:col: error: ..."),
// when the program does not check.
NetworkPtr compile_norm(const std::string& path, std::string& error);
NetworkPtr compile_norm_source(const std::string& name, const std::string& text, std::string& error);

// The outcome of one `test` block of a .norm file.
struct NormTest {
  std::string name;
  bool passed = true;
  std::string failure;  // "file:line:col: expected `pursuit`, got ..." when it failed
};
// Runs the `test` blocks of a .norm file (not those of files it imports),
// each against a fresh agent. False, with the errors in `error`, when the
// file does not compile.
bool test_norm(const std::string& path, std::vector<NormTest>& results, std::string& error);

// Compiling is safe from several threads at once: the parser's shared
// caches are locked inside the library (one file is parsed at a time; the
// checks and the lowering run in parallel). Agents are not shared.

}  // namespace norm::rt
