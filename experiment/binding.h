// The join between the simulator's perception and a norm program: the
// program's input schema is checked once against what perception provides
// (before a run starts, so a mismatch is an error with the norm file's
// name, not a silent wrong answer), then each decision writes the percept
// into the agent's working memory and reads the navigator's settings back.
//
// Perception provides `environment ^topology ^density` and, for each person
// seen, `agent ^id ^distance ^interaction ^target` (std.perception). A norm
// file may declare fewer attributes; it may not declare an input attribute
// perception cannot fill (unless `optional`), and its enums must name every
// value perception reports. The navigator reads `^max-speed` (required),
// `^follow-distance` and `^waypoint` (optional: else 1.2 m and behind).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nav/waypoint.h"
#include "norm/agent.h"
#include "sim/perception.h"

namespace norm::exp {

struct NavSettings {
  double max_speed = 1.0;        // m/s
  double follow_distance = 1.2;  // m
  nav::WaypointMode waypoint = nav::WaypointMode::Behind;
};

class PerceptionBinding {
 public:
  // Checks the agent's program; every problem goes to `errors` as
  // "NAME: error: ..." with NAME the norm file.
  bool bind(rt::Agent& agent, const std::string& name, std::vector<std::string>& errors);
  // Writes one percept (objects appear and disappear as people are seen).
  rt::Status write(rt::Agent& agent, const sim::Percept& p);
  // The navigator's settings from the agent's outputs.
  NavSettings read(const rt::Agent& agent) const;

 private:
  struct EnumMap {
    rt::AttrRef attr;
    std::vector<rt::Val> values;  // by the simulator's enum order
  };
  rt::ObjectId env_ = rt::kNoId;
  EnumMap topology_, density_, interaction_;
  rt::AttrRef id_, distance_, target_;
  bool has_agents_ = false;
  std::uint32_t out_speed_ = rt::kNoId, out_follow_ = rt::kNoId, out_waypoint_ = rt::kNoId;
  rt::Val behind_, in_front_;
  std::vector<rt::ObjectId> objects_;  // by person id (kNoId: not in working memory)
  std::vector<std::uint32_t> seen_;    // stamp of the last frame a person was in
  std::uint32_t stamp_ = 0;
};

}  // namespace norm::exp
