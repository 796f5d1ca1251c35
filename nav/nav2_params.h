// The navigator's parameters from a Nav2 parameter file (nav2_params.yaml),
// as a Nav2 user has them: the MPPI controller's block under
// controller_server.ros__parameters.<controller> (FollowPath), its critics,
// and the velocity smoother's block. Every key is either mapped onto ours,
// or reported by name with its line: an error when it would change the
// behaviour in a way this navigator cannot follow, a warning when it has no
// effect here (visualization, frames, timeouts). docs/navigation.md has the
// table of names.
#pragma once

#include <string>
#include <vector>

#include "nav/mppi.h"
#include "nav/velocity_smoother.h"

namespace norm::nav {

// Default-constructed: this navigator's defaults, which
// examples/office/nav2_params.yaml repeats key for key.
struct NavParams {
  double control_rate = 20;  // Hz: controller_frequency (1 / model_dt)
  MppiConfig mppi;           // batch_size, time_steps, the noise, temperature, gamma, the critics
  SmootherConfig smoother;   // max_accel, max_decel, max_jerk (norm's own)
};

// Reads `text` (the file `file`) over `into`; false when any error was
// found. Messages read "file:line:col: error|warning: message".
bool parse_nav2_params(const std::string& file, const std::string& text, NavParams& into,
                       std::vector<std::string>& errors, std::vector<std::string>& warnings);
bool load_nav2_params(const std::string& path, NavParams& into, std::vector<std::string>& errors,
                      std::vector<std::string>& warnings);

}  // namespace norm::nav
