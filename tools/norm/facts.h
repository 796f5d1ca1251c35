// Perception frames as JSON (`norm run --facts`, one object a line): the
// reader's limits and the conversion of a parsed object into a frame.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "norm/agent.h"
#include "tools/norm/json.h"

namespace norm::cli {

struct FactLimits {
  std::size_t max_line_bytes = std::size_t{32} << 20;  // one frame: 32 MiB of JSON
  std::size_t max_objects = 250'000;                  // input objects in one frame
};

struct FrameOptions {
  // Inputs and attributes the schema does not have are left out and named
  // in `ignored` ("robot", "agent.pose") instead of failing the frame.
  bool ignore_unknown = false;
};

// One JSON object of the facts file into a frame; false with `error`
// (already safe to print: control characters escaped). `header` and `stamp`
// are reserved for what bridges add (a ROS message's header); when the frame
// has no "time", a stamp {sec, nanosec} (ROS 2) or {secs, nsecs} (ROS 1), in
// `header` or alone, gives it.
bool to_frame(const Json& j, rt::Agent& agent, rt::Frame& f, std::string& error, const FactLimits& limits = {},
              const FrameOptions& options = {}, std::vector<std::string>* ignored = nullptr);

}  // namespace norm::cli
