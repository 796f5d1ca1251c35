// Soar's preference semantics (LANGUAGE.md section 6), over operator ids.
#include "compiler/analysis/decision.h"

#include <algorithm>
#include <optional>
#include <set>

namespace norm {

const char* outcome_kind_text(Outcome::Kind k) {
  switch (k) {
    case Outcome::Kind::Selected: return "selected";
    case Outcome::Kind::Indifferent: return "indifferent";
    case Outcome::Kind::Tie: return "tie";
    case Outcome::Kind::Conflict: return "conflict";
    case Outcome::Kind::ConstraintFailure: return "constraint-failure";
    case Outcome::Kind::None: return "none";
  }
  return "?";
}

PreferenceTable::PreferenceTable(const Program& p) {
  build(p);
  by_left_.resize(p.productions.size());
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].left < by_left_.size()) by_left_[entries_[i].left].push_back(i);
}

void PreferenceTable::build(const Program& p) {
  std::set<std::pair<Index, Index>> explicit_pairs, explicit_better;
  for (std::size_t i = 0; i < p.preferences.size(); ++i) {
    const Preference& pf = p.preferences[i];
    entries_.push_back({pf.kind, pf.left, pf.right, static_cast<Index>(i)});
    if (pf.kind == Preference::Kind::Better || pf.kind == Preference::Kind::Indifferent) {
      explicit_pairs.insert({pf.left, pf.right});
      explicit_pairs.insert({pf.right, pf.left});
    }
    if (pf.kind == Preference::Kind::Better && pf.when == kNone) explicit_better.insert({pf.left, pf.right});
  }
  if (p.tiers.empty()) return;
  std::vector<Index> ops = p.operators();
  for (Index a : ops)
    for (Index b : ops) {
      Index ta = p.productions[a].tier, tb = p.productions[b].tier;
      if (ta == kNone || tb == kNone || ta >= tb) continue;
      if (explicit_pairs.count({a, b})) {
        // Only an explicit preference that says something else overrides.
        if (!explicit_better.count({a, b})) overridden_.emplace_back(a, b);
        continue;
      }
      entries_.push_back({Preference::Kind::Better, a, b, kNone});
    }
}

namespace {

// The preferences that apply in one decision, asked the questions each step
// of run_preference_semantics asks.
struct Active {
  const PreferenceTable& table;
  const std::vector<bool>& active;

  bool on(const PreferenceTable::Entry& e) const {
    return e.source == kNone || e.source >= active.size() || active[e.source];
  }
  // (Each looks only at the entries whose left operator it names.)
  bool unary(Index op, Preference::Kind k) const {
    for (std::size_t i : table.by_left(op)) {
      const auto& e = table.entries()[i];
      if (e.kind == k && on(e)) return true;
    }
    return false;
  }
  bool better(Index a, Index b) const {
    for (std::size_t i : table.by_left(a)) {
      const auto& e = table.entries()[i];
      if (e.kind == Preference::Kind::Better && e.right == b && on(e)) return true;
    }
    return false;
  }
  bool binary_eq(Index a, Index b) const {
    for (Index x : {a, b})
      for (std::size_t i : table.by_left(x)) {
        const auto& e = table.entries()[i];
        if (e.kind == Preference::Kind::Indifferent && on(e) && e.right == (x == a ? b : a))
          return true;
      }
    return false;
  }
};

Outcome make(Outcome::Kind k, std::vector<Index> ops) {
  Outcome out;
  out.kind = k;
  if (k == Outcome::Kind::Selected || k == Outcome::Kind::Indifferent) out.winners = std::move(ops);
  else if (k != Outcome::Kind::None) out.involved = std::move(ops);
  return out;
}

// Step 1, require: one required candidate is selected; several, or one that
// is also prohibited, are a constraint failure.
std::optional<Outcome> require_step(const Active& a, const std::vector<Index>& cands) {
  std::vector<Index> required;
  for (Index c : cands)
    if (a.unary(c, Preference::Kind::Require)) required.push_back(c);
  if (required.empty()) return std::nullopt;
  bool fails = required.size() > 1 || a.unary(required[0], Preference::Kind::Prohibit);
  return make(fails ? Outcome::Kind::ConstraintFailure : Outcome::Kind::Selected, required);
}

// Step 3, better/worse: every candidate another one is better than is
// dominated; a conflict impasse (over all of them) only when none is left
// undominated, otherwise the dominated ones drop. A better-cycle beside an
// undominated candidate is no impasse (Soar selects that one); the findings
// report the cycle anyway.
std::optional<Outcome> better_step(const Active& a, std::vector<Index>& rem) {
  std::vector<Index> undominated;
  for (Index c : rem) {
    bool dominated = false;
    for (Index d : rem) dominated = dominated || (d != c && a.better(d, c));
    if (!dominated) undominated.push_back(c);
  }
  if (undominated.empty()) return make(Outcome::Kind::Conflict, rem);
  rem = std::move(undominated);
  return std::nullopt;
}

// Steps 4 and 5: best keeps only the best ones, if any; worst removes the
// worst ones, unless all are.
void best_worst_step(const Active& a, std::vector<Index>& rem) {
  std::vector<Index> best, not_worst;
  for (Index c : rem)
    if (a.unary(c, Preference::Kind::Best)) best.push_back(c);
  if (!best.empty()) rem = best;
  for (Index c : rem)
    if (!a.unary(c, Preference::Kind::Worst)) not_worst.push_back(c);
  if (!not_worst.empty()) rem = not_worst;
}

// Step 6, several left: each must be indifferent, by a numeric (unary)
// indifference or by a binary `=` with every other candidate.
Outcome indifferent_step(const Active& a, const std::vector<Index>& rem) {
  bool all = true;
  for (Index x : rem) {
    if (a.unary(x, Preference::Kind::NumericIndifferent)) continue;
    for (Index y : rem) all = all && (x == y || a.binary_eq(x, y));
  }
  return make(all ? Outcome::Kind::Indifferent : Outcome::Kind::Tie, rem);
}

}  // namespace

// Soar 9.6's run_preference_semantics, step for step (docs/runtime.md §3).
Outcome decide(const Program& p, const PreferenceTable& table, std::vector<Index> cands,
               const std::vector<bool>& active) {
  (void)p;
  std::sort(cands.begin(), cands.end());
  cands.erase(std::unique(cands.begin(), cands.end()), cands.end());
  const Active a{table, active};
  if (cands.empty()) return {};  // None
  if (auto out = require_step(a, cands)) return *out;
  // 2. prohibit and reject remove
  std::vector<Index> rem;
  for (Index c : cands)
    if (!a.unary(c, Preference::Kind::Prohibit) && !a.unary(c, Preference::Kind::Reject)) rem.push_back(c);
  if (rem.empty()) return {};  // None: everything was removed
  // Exit point 1: one left wins before any better/worse is looked at.
  if (rem.size() == 1) return make(Outcome::Kind::Selected, rem);
  if (auto out = better_step(a, rem)) return *out;
  best_worst_step(a, rem);
  if (rem.size() == 1) return make(Outcome::Kind::Selected, rem);
  return indifferent_step(a, rem);
}

}  // namespace norm
