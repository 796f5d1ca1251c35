// Soar's preference semantics (LANGUAGE.md section 6), over operator ids.
#include "compiler/analysis/decision.h"

#include <algorithm>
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

Outcome decide(const Program& p, const PreferenceTable& table, std::vector<Index> cands,
               const std::vector<bool>& active) {
  (void)p;
  std::sort(cands.begin(), cands.end());
  cands.erase(std::unique(cands.begin(), cands.end()), cands.end());
  Outcome out;
  auto on = [&](const PreferenceTable::Entry& e) {
    return e.source == kNone || e.source >= active.size() || active[e.source];
  };
  auto has_unary = [&](Index op, Preference::Kind k) {
    for (const auto& e : table.entries())
      if (e.kind == k && e.left == op && on(e)) return true;
    return false;
  };
  if (cands.empty()) return out;  // None

  // 1. require
  std::vector<Index> required;
  for (Index c : cands)
    if (has_unary(c, Preference::Kind::Require)) required.push_back(c);
  if (required.size() > 1) {
    out.kind = Outcome::Kind::ConstraintFailure;
    out.involved = required;
    return out;
  }
  if (required.size() == 1) {
    if (has_unary(required[0], Preference::Kind::Prohibit)) {
      out.kind = Outcome::Kind::ConstraintFailure;
      out.involved = required;
      return out;
    }
    out.kind = Outcome::Kind::Selected;
    out.winners = required;
    return out;
  }
  // 2. prohibit and reject remove
  std::vector<Index> rem;
  for (Index c : cands)
    if (!has_unary(c, Preference::Kind::Prohibit) && !has_unary(c, Preference::Kind::Reject))
      rem.push_back(c);
  if (rem.empty()) return out;  // None: everything was removed

  // 3. better / worse among the remaining candidates
  auto better = [&](Index a, Index b) {
    for (const auto& e : table.entries())
      if (e.kind == Preference::Kind::Better && e.left == a && e.right == b && on(e)) return true;
    return false;
  };
  // Candidates on a better-cycle (including A > B > A) conflict.
  std::size_t n = rem.size();
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) reach[i][j] = i != j && better(rem[i], rem[j]);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < n; ++i)
      if (reach[i][k])
        for (std::size_t j = 0; j < n; ++j)
          if (reach[k][j]) reach[i][j] = true;
  std::vector<Index> cyclic;
  for (std::size_t i = 0; i < n; ++i)
    if (reach[i][i]) cyclic.push_back(rem[i]);
  if (!cyclic.empty()) {
    out.kind = Outcome::Kind::Conflict;
    out.involved = cyclic;
    return out;
  }
  std::vector<Index> undominated;
  for (Index c : rem) {
    bool dominated = false;
    for (Index d : rem) dominated = dominated || (d != c && better(d, c));
    if (!dominated) undominated.push_back(c);
  }
  rem = undominated;

  // 4. best keeps only the best ones, if any
  std::vector<Index> best;
  for (Index c : rem)
    if (has_unary(c, Preference::Kind::Best)) best.push_back(c);
  if (!best.empty()) rem = best;
  // 5. worst removes the worst ones, unless all are
  std::vector<Index> not_worst;
  for (Index c : rem)
    if (!has_unary(c, Preference::Kind::Worst)) not_worst.push_back(c);
  if (!not_worst.empty()) rem = not_worst;

  // 6. one left: selected; all mutually indifferent: selected by policy
  if (rem.size() == 1) {
    out.kind = Outcome::Kind::Selected;
    out.winners = rem;
    return out;
  }
  auto indifferent = [&](Index a, Index b) {
    for (const auto& e : table.entries())
      if (e.kind == Preference::Kind::Indifferent && on(e) &&
          ((e.left == a && e.right == b) || (e.left == b && e.right == a)))
        return true;
    return has_unary(a, Preference::Kind::NumericIndifferent) &&
           has_unary(b, Preference::Kind::NumericIndifferent);
  };
  bool all = true;
  for (std::size_t i = 0; i < rem.size() && all; ++i)
    for (std::size_t j = i + 1; j < rem.size() && all; ++j) all = indifferent(rem[i], rem[j]);
  out.kind = all ? Outcome::Kind::Indifferent : Outcome::Kind::Tie;
  (all ? out.winners : out.involved) = rem;
  return out;
}

}  // namespace norm
