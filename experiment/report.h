// The experiment's report: one self-contained HTML page (it opens offline,
// with no server) with the tables and, per run, the thesis's Figures 5-10
// (speed, speed limit and distance to the person over time, the norm
// decisions as coloured bands; acceleration and jerk) and a top-down replay
// (walls, regions, people, the robot, the followed person, the planned
// path) with play/pause and a time slider. The plots are drawn by uPlot,
// bundled into the page at build time (experiment/report/).
#pragma once

#include <string>
#include <vector>

#include "experiment/closed_loop.h"
#include "experiment/table.h"

namespace norm::exp {

// Whether this build bundles the plotting library (else write_report fails).
bool report_available();

// "" or the error. `scenarios[i]` is the scenario of the runs named
// `scenario_names[i]`.
std::string write_report(const std::string& path, const std::vector<RunResult>& runs,
                         const std::vector<RunRecord>& records,
                         const std::vector<const sim::Scenario*>& scenarios,
                         const std::vector<std::string>& scenario_names,
                         const std::string& command_line);

}  // namespace norm::exp
