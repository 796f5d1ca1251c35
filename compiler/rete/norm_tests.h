// `test` blocks (LANGUAGE.md section 9) run against the runtime: each test
// gets a fresh agent; each `given` replaces the perception and runs one
// cycle; each `expect` checks that cycle's decision.
#pragma once

#include <string>
#include <vector>

#include "compiler/diag/source.h"
#include "compiler/sema/program.h"
#include "norm/agent.h"

namespace norm {

struct NormTestResult {
  std::string name;
  bool passed = true;
  std::string failure;  // "file:line:col: expected `pursuit`, got ..."
  Loc loc;
};

// The tests of the program's main file (not those of files it imports).
std::vector<NormTestResult> run_norm_tests(const Program& p, const rt::NetworkPtr& net, const SourceManager& sm);

// The perception of a `given` step as a runtime frame.
rt::Frame frame_of(const Program& p, const UnitTest::Step& given, rt::Agent& agent);

}  // namespace norm
