// Soar's decision procedure over a set of candidate operators, with the
// program's preferences (explicit, tier-implied, conditional when active).
// LANGUAGE.md section 6. A pure function: the analysis runs it on every
// region of working memory, the runtime on every cycle.
#pragma once

#include <vector>

#include "compiler/sema/program.h"

namespace norm {

struct Outcome {
  enum class Kind { Selected, Indifferent, Tie, Conflict, ConstraintFailure, None } kind = Kind::None;
  std::vector<Index> winners;   // Selected: one; Indifferent: the mutually indifferent set
  std::vector<Index> involved;  // Tie / Conflict / ConstraintFailure: the operators concerned
};
const char* outcome_kind_text(Outcome::Kind k);

// The binary relations between operators, explicit and implied by tiers.
class PreferenceTable {
 public:
  explicit PreferenceTable(const Program& p);
  // Preferences (indices into p.preferences) plus tier-implied ones (kNone).
  struct Entry {
    Preference::Kind kind;
    Index left, right;
    Index source;  // index into p.preferences, or kNone when implied by tiers
  };
  const std::vector<Entry>& entries() const { return entries_; }
  // The positions in entries() of those whose left operator is `op`.
  const std::vector<std::size_t>& by_left(Index op) const {
    static const std::vector<std::size_t> none;
    return op < by_left_.size() ? by_left_[op] : none;
  }
  // Tier-implied A > B pairs dropped because an explicit preference exists.
  const std::vector<std::pair<Index, Index>>& overridden() const { return overridden_; }

 private:
  void build(const Program& p);
  std::vector<Entry> entries_;
  std::vector<std::vector<std::size_t>> by_left_;  // by production index
  std::vector<std::pair<Index, Index>> overridden_;
};

// `active[i]`: whether p.preferences[i] applies (conditional ones may not).
Outcome decide(const Program& p, const PreferenceTable& table, std::vector<Index> candidates,
               const std::vector<bool>& active);

}  // namespace norm
