// Helpers shared by the unit tests: compile text held in memory.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compiler/diag/render.h"
#include "compiler/sema/compile.h"

namespace norm::test {

struct Result {
  std::optional<Program> program;
  std::vector<Diagnostic> diags;
  std::string text;  // all diagnostics rendered

  std::vector<std::string> codes() const {
    std::vector<std::string> out;
    for (const auto& d : diags) out.push_back(d.code);
    return out;
  }
  bool has(const std::string& code) const {
    for (const auto& d : diags)
      if (d.code == code) return true;
    return false;
  }
};

inline Result compile(const std::string& text, const std::string& name = "test.norm") {
  SourceManager sm;
  DiagnosticBag bag;
  Result r;
  r.program = compile_source(name, text, sm, bag);
  r.diags = bag.all();
  for (const auto& d : r.diags) r.text += render_text(d, sm);
  return r;
}

// The perception schema of the thesis, inline, for self-contained tests.
inline const char* kSchema = R"(
enum topology { open, corridor }
enum interaction { following, arrived }
enum waypoint { behind, in-front }
input environment { ^topology topology ^density int }
input agent multiple { ^id int unique ^distance length ^interaction interaction ^target bool unique }
output { ^max-speed speed = 1.0 m/s ^waypoint waypoint = behind }
behavior slowed { ^max-speed 0.4 m/s }
)";

}  // namespace norm::test
