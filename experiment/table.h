// Table III: the runs grouped by scenario and system, the metrics averaged
// over seeds (and their standard deviation), printed as an aligned text
// table, Markdown, CSV or JSON.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiment/metrics.h"
#include "experiment/provenance.h"

namespace norm::exp {

// One run's result as the tables need it (also what a JSON Lines record holds).
struct RunRecord {
  std::string scenario, system, norms;
  std::string calibration = "brisk";  // of the followed person (see `norm experiment --calibration`)
  std::string nav_perception = "truth";  // what the navigator sees of people (`--nav-perception`)
  std::uint64_t seed = 0;
  Metrics metrics;
  double simulated = 0, wall = 0;  // s
  Provenance from;    // digests and place in the sweep (unknown in records of older builds)
  std::string where;  // "file:line" it was read from (not written)
};

struct TableRow {
  std::string scenario, system;
  std::size_t runs = 0;
  Metrics mean, std;  // over the seeds (std: sample standard deviation, 0 for one run)
};

// Rows in the order scenarios and systems first appear in `runs`.
std::vector<TableRow> aggregate(const std::vector<RunRecord>& runs);

enum class TableFormat { Text, Markdown, Csv, Json };
bool parse_table_format(const std::string& s, TableFormat& out);

// `columns`: metric names (metric_infos()); `with_std`: "mean ± std" cells.
std::string render_table(const std::vector<TableRow>& rows, const std::vector<std::string>& columns,
                         TableFormat format, bool with_std, const std::string& title);

// The thesis's Table III columns, and the social-navigation ones.
const std::vector<std::string>& table3_columns();
const std::vector<std::string>& social_columns();
// The reference norms' impasses, the limit switches and the jerk around
// them, the mean squares of acceleration and jerk, the speed's change per cycle.
const std::vector<std::string>& decision_columns();

// The go-beyond comparison, one line per scenario that has the systems it
// needs: norms-smooth against norms (the jerk around limit switches, the
// switches a minute, the violation share, against the targets ≥ 2x and
// ≤ +1 point, said plainly when missed) and against the two baselines
// (distance, duration: between them, better than both, or worse).
std::string render_summary(const std::vector<TableRow>& rows, TableFormat format);

// One run as a JSON object on one line, its provenance (when known) as
// "sweep":{"run","runs","shard","shards","digest"} and
// "digests":{"build","norms","scenario"}; the inverse is in the CLI (merge).
std::string run_json(const RunRecord& r);

}  // namespace norm::exp
