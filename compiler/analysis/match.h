// Concrete matching: does a production match a working memory? Evaluated
// from scratch by backtracking over the conditions. Slow and obviously
// right: the reference for the symbolic analysis and for the RETE.
#pragma once

#include <vector>

#include "compiler/analysis/wm.h"

namespace norm {

// Computes the derived attributes: runs every rule to quiescence (rules
// are monotone here: they only add derived values). Rules that depend on
// themselves through negation are evaluated in declaration order, once per
// round, until nothing changes (bounded).
void elaborate(const Program& p, WorkingMemory& wm);
// The same, given rules_of(p): for a caller that elaborates many memories
// of one program (the analysis, once a region), which would otherwise pass
// over every production for each.
void elaborate(const Program& p, const std::vector<Index>& rules, WorkingMemory& wm);
// The productions of `p` that are rules (Production::Kind::Rule), in order.
std::vector<Index> rules_of(const Program& p);

// True when production `prod` has at least one instance in `wm` (which
// must be elaborated when the program has rules).
bool matches(const Program& p, Index prod, const WorkingMemory& wm);

// The number of instances (distinct combinations of matched elements).
std::size_t count_instances(const Program& p, Index prod, const WorkingMemory& wm);

// The values bound to the value variables of every instance, one vector per
// instance by variable index (nullopt for object variables and for
// variables an instance leaves unbound): what an instance's actions write.
std::vector<std::vector<std::optional<Value>>> instance_values(const Program& p, Index prod,
                                                               const WorkingMemory& wm);

// The operators proposed in `wm`, in index order.
std::vector<Index> proposed(const Program& p, const WorkingMemory& wm);

// For each preference, whether it applies in `wm` (its `when` holds, or it
// has none).
std::vector<bool> active_preferences(const Program& p, const WorkingMemory& wm);

// Whether value `v` passes the constant test `t` (not a variable's): a
// relation with its value, or one of its disjuncts. The matcher's test, and
// the proposal screen's (screen.h), which must agree with it.
bool passes_constant(const ValueTest& t, const Value& v);

// Compares two values of the same type with a relation.
bool compare(const Value& a, Rel rel, const Value& b);

}  // namespace norm
