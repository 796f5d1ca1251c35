// `norm sim`: runs a scenario's crowd and writes what happened: the
// trajectories (--record) and the perception frames the norms would get
// (--frames, the JSON shape `norm run --facts` reads).
#pragma once

#include <string>

namespace norm::cli {

struct SimArgs {
  std::string scenario;      // .yaml, or a pedsim_ros .xml
  bool no_robot = false;     // people only (the robot is not a body they avoid)
  std::string record;        // JSON Lines of positions; "" none
  std::string frames;        // JSON Lines of perception frames; "" none
  double every = 0.1;        // s between records and frames
  double duration = -1;      // s; < 0: the scenario's
  bool timing = false;       // print the computing time per step
  bool hash = false;         // print the hash of the final state
};
int run_sim(const SimArgs& args);

}  // namespace norm::cli
