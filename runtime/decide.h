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
#include "runtime/small_sort.h"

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
  //
  // The procedure is a function of the candidates and of which conditional
  // preferences apply, so when neither changed since the last call, the
  // last answer is given again (Soar runs it anew each decision; the
  // result is the same): a cycle that changes nothing the decision reads
  // costs a comparison, not a decision over every candidate.
  // `epoch` names the candidate list: the caller gives the same epoch only
  // for the same list, so a list unchanged since the last call is known
  // the same without comparing it (another epoch: compared).
  template <class Active>
  OutcomeKind decide(const std::vector<std::uint32_t>& cands, std::uint64_t epoch, Active&& active,
                     std::vector<std::uint32_t>& set, std::vector<double>& weights) {
    bool same = have_last_ && (epoch == last_epoch_ || cands == last_cands_);
    last_epoch_ = epoch;
    for (std::uint32_t i : conditional_) {
      std::uint8_t on = active(net_.preferences[i].when) ? 1 : 0;
      same = same && on == on_[i];
      on_[i] = on;
    }
    if (same) {
      assign_small(set, last_set_);
      assign_small(weights, last_weights_);
      return last_kind_;
    }
    last_kind_ = run(cands, set, weights);
    last_cands_.assign(cands.begin(), cands.end());
    last_set_.assign(set.begin(), set.end());
    last_weights_.assign(weights.begin(), weights.end());
    have_last_ = true;
    return last_kind_;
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
  bool mark_tier_dominated();
  std::uint32_t tier(std::uint32_t op) const;  // its production's tier, or kNil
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
  std::vector<std::uint32_t> tiers_;
  // the last call's inputs and answer (decide)
  bool have_last_ = false;
  std::uint64_t last_epoch_ = 0;
  OutcomeKind last_kind_ = OutcomeKind::None;
  std::vector<std::uint32_t> last_cands_, last_set_;
  std::vector<double> last_weights_;  // mark_tier_dominated's scratch: the remaining candidates' tiers, sorted
};

}  // namespace norm::rt
