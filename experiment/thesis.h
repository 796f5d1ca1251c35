// Our runs beside the thesis's Table III (examples/office/thesis-table3.csv):
// per scenario, the thesis's numbers and ours (mean ± standard deviation
// over the seeds), and for each ordering the thesis reports, whether it
// holds in the thesis's table and in our runs (by the means, and seed by
// seed).
#pragma once

#include <string>
#include <vector>

#include "experiment/table.h"

namespace norm::exp {

struct ThesisRow {
  int scenario = 0;    // office-<scenario>
  std::string system;  // baseline-slow, baseline-fast, norms
  double distance = 0, duration = 0, violation = 0, violation_share = 0, accel_energy = 0, jerk_energy = 0;
};

// Reads the CSV (# comments, a header line, then rows); "" or the error with file:line.
std::string read_thesis_table(const std::string& path, std::vector<ThesisRow>& out);

// Markdown or text: one table per scenario that both have, then the orderings.
std::string render_thesis_comparison(const std::vector<RunRecord>& records, const std::vector<ThesisRow>& thesis,
                                     TableFormat format);

}  // namespace norm::exp
