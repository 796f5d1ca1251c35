#include "runtime/decide.h"

#include <algorithm>

namespace norm::rt {

Decider::Decider(const Network& net) : net_(net) {
  std::size_t n = net.operators.size();
  unary_.resize(n);
  binary_.resize(n);
  paired_.resize(n);
  pos_.assign(n, kNil);
  on_.assign(net.preferences.size(), 1);
  for (std::uint32_t i = 0; i < net.preferences.size(); ++i) {
    const Preference& p = net.preferences[i];
    if (p.when != kNil) conditional_.push_back(i);
    if (p.kind == PrefKind::Better || p.kind == PrefKind::Indifferent) {
      binary_[p.left].push_back(i);
      binary_[p.right].push_back(i);
      paired_[p.left].push_back(p.right);
      paired_[p.right].push_back(p.left);
    } else {
      unary_[p.left].push_back(i);
    }
  }
  for (auto& v : paired_) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  rem_.reserve(n);
  tmp_.reserve(n);
  tiers_.reserve(n);
  last_cands_.reserve(n);
  last_set_.reserve(n);
  last_weights_.reserve(n);
}

bool Decider::unary(std::uint32_t op, PrefKind k) const {
  for (std::uint32_t i : unary_[op])
    if (net_.preferences[i].kind == k && on_[i]) return true;
  return false;
}

bool Decider::explicit_pair(std::uint32_t a, std::uint32_t b) const {
  return std::binary_search(paired_[a].begin(), paired_[a].end(), b);
}

std::uint32_t Decider::tier(std::uint32_t op) const { return net_.productions[net_.operators[op]].tier; }

bool Decider::tier_better(std::uint32_t a, std::uint32_t b) const {
  std::uint32_t ta = tier(a), tb = tier(b);
  return ta != kNil && tb != kNil && ta < tb && !explicit_pair(a, b);
}

// Marks dominated_[i] for every remaining candidate rem_[i] that another
// remaining candidate is better than (explicitly or by tiers); returns
// whether any better/worse relation holds among them.
bool Decider::mark_dominated() {
  const std::size_t k = rem_.size();
  dominated_.assign(k, 0);
  for (std::size_t i = 0; i < k; ++i) pos_[rem_[i]] = static_cast<std::uint32_t>(i);
  bool any = false;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::uint32_t pi : binary_[rem_[i]]) {
      const Preference& p = net_.preferences[pi];
      if (p.kind != PrefKind::Better || p.left != rem_[i] || p.right == p.left || !on_[pi]) continue;
      if (pos_[p.right] == kNil) continue;
      dominated_[pos_[p.right]] = 1;
      any = true;
    }
  }
  any = mark_tier_dominated() || any;
  for (std::uint32_t c : rem_) pos_[c] = kNil;
  return any;
}

// By tiers: b is dominated when some remaining a has a lower tier and no
// explicit preference between the two (tier_better). Counted instead of
// tried pair by pair: of the candidates below b's tier, as many as b has
// explicit partners among them are exempt; any more dominate it. The
// same verdicts as every pair, in O(k log k) plus b's partners.
bool Decider::mark_tier_dominated() {
  tiers_.clear();
  for (std::uint32_t c : rem_) {
    std::uint32_t t = tier(c);
    if (t != kNil) tiers_.push_back(t);
  }
  if (tiers_.size() < 2) return false;
  std::sort(tiers_.begin(), tiers_.end());
  bool any = false;
  for (std::size_t j = 0; j < rem_.size(); ++j) {
    std::uint32_t tb = tier(rem_[j]);
    if (tb == kNil) continue;
    auto below = static_cast<std::size_t>(std::lower_bound(tiers_.begin(), tiers_.end(), tb) - tiers_.begin());
    if (below == 0) continue;
    std::size_t exempt = 0;
    if (below <= paired_[rem_[j]].size())
      for (std::uint32_t o : paired_[rem_[j]]) {
        if (pos_[o] == kNil) continue;
        std::uint32_t to = tier(o);
        exempt += to != kNil && to < tb;
      }
    if (below > exempt) {
      dominated_[j] = 1;
      any = true;
    }
  }
  return any;
}

bool Decider::numeric(std::uint32_t op, double* sum) const {
  bool any = false;
  for (std::uint32_t i : unary_[op])
    if (net_.preferences[i].kind == PrefKind::NumericIndifferent && on_[i]) {
      any = true;
      if (sum) *sum += net_.preferences[i].weight;
    }
  return any;
}

bool Decider::binary_indifferent(std::uint32_t a, std::uint32_t b) const {
  for (std::uint32_t pi : binary_[a]) {
    const Preference& p = net_.preferences[pi];
    if (p.kind == PrefKind::Indifferent && on_[pi] && (p.left == b || p.right == b)) return true;
  }
  return false;
}

OutcomeKind Decider::run(const std::vector<std::uint32_t>& cands, std::vector<std::uint32_t>& set,
                         std::vector<double>& weights) {
  set.clear();
  weights.clear();
  if (cands.empty()) return OutcomeKind::None;

  // require: one is selected, several fail (so does a required and prohibited one)
  for (std::uint32_t c : cands)
    if (unary(c, PrefKind::Require)) set.push_back(c);
  if (set.size() > 1) return OutcomeKind::ConstraintFailure;
  if (set.size() == 1) return unary(set[0], PrefKind::Prohibit) ? OutcomeKind::ConstraintFailure : OutcomeKind::Selected;

  // prohibit and reject remove
  rem_.clear();
  for (std::uint32_t c : cands)
    if (!unary(c, PrefKind::Prohibit) && !unary(c, PrefKind::Reject)) rem_.push_back(c);
  if (rem_.empty()) return OutcomeKind::None;

  // Exit point 1 of Soar's run_preference_semantics: one candidate left wins.
  if (rem_.size() == 1) {
    set.push_back(rem_[0]);
    return OutcomeKind::Selected;
  }

  // better/worse: every candidate another candidate is better than is
  // dominated (Soar's CONFLICTED flag). Only when none is left undominated is
  // it a conflict impasse (over all of them); otherwise the dominated drop,
  // so `a > b`, `b > a` and an unrelated `c` select `c`, as Soar does.
  if (mark_dominated()) {
    tmp_.clear();
    for (std::size_t j = 0; j < rem_.size(); ++j)
      if (!dominated_[j]) tmp_.push_back(rem_[j]);
    if (tmp_.empty()) {
      set.assign(rem_.begin(), rem_.end());
      return OutcomeKind::Conflict;
    }
    rem_.swap(tmp_);
  }

  // best keeps the best ones, if any; worst drops the worst ones, unless all are
  tmp_.clear();
  for (std::uint32_t c : rem_)
    if (unary(c, PrefKind::Best)) tmp_.push_back(c);
  if (!tmp_.empty()) rem_.swap(tmp_);
  tmp_.clear();
  for (std::uint32_t c : rem_)
    if (!unary(c, PrefKind::Worst)) tmp_.push_back(c);
  if (!tmp_.empty()) rem_.swap(tmp_);

  if (rem_.size() == 1) {
    set.push_back(rem_[0]);
    return OutcomeKind::Selected;
  }
  // Several: selected by policy only when each is indifferent, as Soar
  // checks it: a candidate with a numeric (unary) indifference passes; any
  // other needs a binary `=` with every other candidate.
  bool all = true;
  for (std::size_t i = 0; i < rem_.size() && all; ++i) {
    if (numeric(rem_[i], nullptr)) continue;
    for (std::size_t j = 0; j < rem_.size() && all; ++j)
      all = i == j || binary_indifferent(rem_[i], rem_[j]);
  }
  set.assign(rem_.begin(), rem_.end());
  if (!all) return OutcomeKind::Tie;
  for (std::uint32_t c : set) {
    double w = 0;
    numeric(c, &w);
    weights.push_back(w);
  }
  return OutcomeKind::Indifferent;
}

}  // namespace norm::rt
