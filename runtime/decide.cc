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
}

bool Decider::unary(std::uint32_t op, PrefKind k) const {
  for (std::uint32_t i : unary_[op])
    if (net_.preferences[i].kind == k && on_[i]) return true;
  return false;
}

bool Decider::explicit_pair(std::uint32_t a, std::uint32_t b) const {
  return std::binary_search(paired_[a].begin(), paired_[a].end(), b);
}

bool Decider::tier_better(std::uint32_t a, std::uint32_t b) const {
  std::uint32_t ta = net_.productions[net_.operators[a]].tier, tb = net_.productions[net_.operators[b]].tier;
  return ta != kNil && tb != kNil && ta < tb && !explicit_pair(a, b);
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

  // better/worse over the remaining ones, as bit rows
  const std::size_t k = rem_.size(), words = (k + 63) / 64;
  better_.assign(k * words, 0);
  for (std::size_t i = 0; i < k; ++i) pos_[rem_[i]] = static_cast<std::uint32_t>(i);
  auto set_bit = [&](std::vector<std::uint64_t>& m, std::size_t i, std::size_t j) {
    m[i * words + j / 64] |= std::uint64_t(1) << (j % 64);
  };
  auto bit = [&](const std::vector<std::uint64_t>& m, std::size_t i, std::size_t j) {
    return (m[i * words + j / 64] >> (j % 64)) & 1;
  };
  bool any_edge = false;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::uint32_t pi : binary_[rem_[i]]) {
      const Preference& p = net_.preferences[pi];
      if (p.kind != PrefKind::Better || p.left != rem_[i] || !on_[pi]) continue;
      if (pos_[p.right] == kNil) continue;
      set_bit(better_, i, pos_[p.right]);
      any_edge = true;
    }
    for (std::size_t j = 0; j < k; ++j)
      if (i != j && tier_better(rem_[i], rem_[j])) {
        set_bit(better_, i, j);
        any_edge = true;
      }
  }
  for (std::uint32_t c : rem_) pos_[c] = kNil;

  if (any_edge) {
    // Conflict: candidates on a better-cycle (A > B > A included).
    reach_ = better_;
    for (std::size_t m = 0; m < k; ++m)
      for (std::size_t i = 0; i < k; ++i)
        if (bit(reach_, i, m))
          for (std::size_t w = 0; w < words; ++w) reach_[i * words + w] |= reach_[m * words + w];
    for (std::size_t i = 0; i < k; ++i)
      if (bit(reach_, i, i)) set.push_back(rem_[i]);
    if (!set.empty()) return OutcomeKind::Conflict;
    tmp_.clear();
    for (std::size_t j = 0; j < k; ++j) {
      bool dominated = false;
      for (std::size_t i = 0; i < k && !dominated; ++i) dominated = bit(better_, i, j);
      if (!dominated) tmp_.push_back(rem_[j]);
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
  // Several: selected by chance only when all are mutually indifferent.
  auto numeric = [&](std::uint32_t op, double* sum) {
    bool any = false;
    for (std::uint32_t i : unary_[op])
      if (net_.preferences[i].kind == PrefKind::NumericIndifferent && on_[i]) {
        any = true;
        if (sum) *sum += net_.preferences[i].weight;
      }
    return any;
  };
  auto indifferent = [&](std::uint32_t a, std::uint32_t b) {
    for (std::uint32_t pi : binary_[a]) {
      const Preference& p = net_.preferences[pi];
      if (p.kind == PrefKind::Indifferent && on_[pi] && (p.left == b || p.right == b)) return true;
    }
    return numeric(a, nullptr) && numeric(b, nullptr);
  };
  bool all = true;
  for (std::size_t i = 0; i < rem_.size() && all; ++i)
    for (std::size_t j = i + 1; j < rem_.size() && all; ++j) all = indifferent(rem_[i], rem_[j]);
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
