// Soar's preference semantics over the operators proposed in one cycle
// (LANGUAGE.md section 6), written for the runtime: per-operator adjacency
// lists, bit rows over the candidates, scratch reused between cycles. The
// analysis has its own implementation (compiler/analysis/decision.h); the
// tests run both on the same inputs.
#pragma once

#include <cstdint>
#include <vector>

#include "norm/agent.h"
#include "runtime/network.h"

namespace norm::rt {


class Decider {
 public:
  explicit Decider(const Network& net);

  // Soar 9.6's run_preference_semantics, step for step (docs/runtime.md §3).
  // `cands`: operator numbers, sorted and distinct. `active(p)`: whether
  // preference-condition production p matches. On return `set` holds the
  // winner (Selected), the indifferent candidates (Indifferent), or the
  // operators of the impasse (Conflict: every remaining candidate, all
  // dominated, as Soar reports it); `weights` the summed numeric indifference
  // of each in `set` (Indifferent only).
  template <class Active>
  OutcomeKind decide(const std::vector<std::uint32_t>& cands, Active&& active, std::vector<std::uint32_t>& set,
                     std::vector<double>& weights) {
    for (std::uint32_t i : conditional_) on_[i] = active(net_.preferences[i].when);
    return run(cands, set, weights);
  }
  // Whether preference i applied in the last decision.
  bool was_on(std::uint32_t pref) const { return on_[pref] != 0; }
  // Whether `a` is better than `b` by tiers (no explicit preference between them).
  bool tier_better(std::uint32_t a, std::uint32_t b) const;

 private:
  OutcomeKind run(const std::vector<std::uint32_t>& cands, std::vector<std::uint32_t>& set,
                  std::vector<double>& weights);
  bool unary(std::uint32_t op, PrefKind k) const;
  bool explicit_pair(std::uint32_t a, std::uint32_t b) const;
  bool mark_dominated();
  // Whether `op` has an active numeric indifference; adds the weights to *sum.
  bool numeric(std::uint32_t op, double* sum) const;
  bool binary_indifferent(std::uint32_t a, std::uint32_t b) const;

  const Network& net_;
  std::vector<std::vector<std::uint32_t>> unary_;   // by operator: preference indices
  std::vector<std::vector<std::uint32_t>> binary_;  // by operator: preferences where it is left or right
  std::vector<std::vector<std::uint32_t>> paired_;  // by operator: sorted operators with an explicit binary preference
  std::vector<std::uint8_t> on_;
  std::vector<std::uint32_t> conditional_;  // preferences with a `when`
  std::vector<std::uint32_t> pos_;  // by operator: its position among the candidates, or kNil
  std::vector<std::uint8_t> dominated_;  // by position in rem_
  std::vector<std::uint32_t> rem_, tmp_;
};

}  // namespace norm::rt
