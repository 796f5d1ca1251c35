// A quick, exact answer to "which operators does this working memory
// propose", for the pairwise analysis, which asks it once a query over
// hundreds of operators. Each operator keeps the constant tests of its
// positive conditions, attribute by attribute; an operator none of whose
// candidate values passes one of them cannot match, and is refused without
// the backtracking matcher. The rest go to the matcher (match.h), so the
// answer is always the matcher's: `ProposalScreen::proposed(wm)` equals
// `proposed(p, wm)` (tests/unit/analysis_property_test.cc checks it on
// every memory of the brute-force grid).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "compiler/analysis/wm.h"

namespace norm {

class ProposalScreen {
 public:
  explicit ProposalScreen(const Program& p);

  // The operators proposed in `wm`, in index order, as proposed() gives them.
  std::vector<Index> proposed(const WorkingMemory& wm) const;

  // Which preferences apply in `wm`, as active_preferences() says: only
  // the conditional ones are matched.
  std::vector<bool> active_preferences(const WorkingMemory& wm) const;
  // The positions of the conditional preferences (a `when`).
  const std::vector<std::size_t>& conditional() const { return conditional_; }

  // How many operators the screen refused and how many reached the matcher
  // since it was made (the tests check that the index does refuse).
  std::size_t refused() const { return refused_; }
  std::size_t matched() const { return matched_; }

 private:
  // One positive condition's constant tests on one attribute: some value
  // in the memory must pass all of them.
  struct Check {
    Index type = kNone;  // the pattern's object type (kStateType: the state)
    Index attr = kNone;
    VarId var = 0;       // the pattern's object variable (0: the state)
    std::vector<const ValueTest*> tests;
  };
  using Bits = std::vector<std::uint64_t>;  // one bit an operator, by position in ops_
  // A bool, enum or real attribute of an object type (or the state): for
  // each class of its values that no test tells apart, the operators
  // whose tests on it that value passes. An operator's tests on one
  // variable's attribute all read the same value, so they count as one.
  struct Indexed {
    Index type = kNone, attr = kNone;
    TypeKind kind = TypeKind::Enum;
    std::vector<double> cuts;  // real: the constants, sorted; value classes below
    std::vector<Bits> by_class;  // bool, enum: by the value's integer; real: see value_class
    Bits unchecked;              // the operators without a test here: all an absent value lets by
  };
  void build_index();
  void index_attribute(Indexed& x, const std::vector<std::pair<std::size_t, Check>>& checks);
  bool may_match(const std::vector<Check>& checks, const WorkingMemory& wm) const;
  // The class of value `v` in `x` (real: 2i+1 for cuts[i] itself, 2i for
  // the gap below it, 2k above them all); nothing when `v` does not fit.
  std::optional<std::size_t> value_class(const Indexed& x, const Value& v) const;
  // The operators the index lets through; false when `wm` does not fit it
  // (then every operator is checked in full).
  bool indexed_candidates(const WorkingMemory& wm, Bits& bits) const;

  const Program& p_;
  std::vector<Index> ops_;
  std::vector<std::vector<Check>> checks_;  // by position in ops_: all of them
  std::vector<std::vector<Check>> rest_;    // those the index does not answer
  std::vector<Indexed> index_;
  std::vector<std::size_t> conditional_;
  mutable std::size_t refused_ = 0, matched_ = 0;
};

}  // namespace norm
