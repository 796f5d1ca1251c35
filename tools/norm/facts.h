// Perception frames as JSON (`norm run --facts`, one object a line): the
// reader's limits and the conversion of a parsed object into a frame.
#pragma once

#include <cstddef>
#include <string>

#include "norm/agent.h"
#include "tools/norm/json.h"

namespace norm::cli {

struct FactLimits {
  std::size_t max_line_bytes = std::size_t{32} << 20;  // one frame: 32 MiB of JSON
  std::size_t max_objects = 250'000;                  // input objects in one frame
};

// One JSON object of the facts file into a frame; false with `error`
// (already safe to print: control characters escaped).
bool to_frame(const Json& j, rt::Agent& agent, rt::Frame& f, std::string& error, const FactLimits& limits = {});

}  // namespace norm::cli
