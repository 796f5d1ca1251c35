// The preference analysis: every region of working memory the schema allows,
// the exact set of operators proposed there, and the decision Soar would
// make, found symbolically (exactly, for the language's fragment) with a
// concrete witness for each region.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "compiler/analysis/chatter.h"
#include "compiler/analysis/decision.h"
#include "compiler/analysis/wm.h"

namespace norm {

struct AnalysisOptions {
  // Objects of one multiple input the search may create for a witness. The
  // analysis is exact when no region needs more; otherwise it says so.
  int max_objects = 4;
  std::size_t max_regions = 200000;
  // Search steps for the whole analysis (deterministic, unlike a time
  // limit); when spent, the analysis stops and says it is not exact.
  long max_work = 2'000'000;
  // Bases with more operators are analysed pairwise (targeted queries:
  // every finding real, X cells exact, nothing claimed absent): full
  // enumeration grows exponentially with unrelated operators.
  std::size_t pairwise_above = 40;
};

// One feasible combination: exactly these operators proposed, exactly these
// conditional preferences active.
struct Region {
  std::vector<Index> candidates;
  std::vector<bool> active;  // by preference index
  Outcome outcome;
  WorkingMemory witness;
};

// A witness as the findings print it, limited to the attributes some
// condition tests: "topology=corridor density=sparse, agent 1: target=true
// distance=2 m". Made once per program (it collects those attributes).
class WitnessText {
 public:
  explicit WitnessText(const Program& p);
  std::string operator()(const WorkingMemory& wm) const;

 private:
  const Program& p_;
  std::set<std::pair<Index, Index>> tested_;  // (object type, attribute)
};

struct Analysis {
  std::vector<Region> regions;
  bool exact = true;                  // false: see `unknowns`
  bool pairwise = false;     // found by the pairwise mode (AnalysisOptions::pairwise_above)
  bool pairs_exact = false;  // pairwise: every operator and pair query was decided
  std::vector<std::string> unknowns;  // why some part is not decided exactly
  // co[a][b]: operators a and b are proposed together in some region (by
  // operator position in p.operators()).
  std::vector<Index> operators;
  std::vector<std::vector<bool>> co;
  // Gaps seen from each operator: a working memory where nothing is
  // proposed and the operator misses by one test ("distance=4 m: pursuit
  // needs ^distance > 4 m").
  std::vector<std::string> near_misses;
  std::vector<Chatter> chatter;  // the chatter lint (compiler/analysis/chatter.h)
  long chatter_steps = 0;        // search steps the lint took (its own budget)
  std::size_t searches = 0;  // symbolic searches run (the rest reused a witness)
  long steps = 0;            // search steps they took (the budget's unit)
};

Analysis analyze(const Program& p, const AnalysisOptions& opts = {});

}  // namespace norm
