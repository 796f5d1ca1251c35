// Private to the analysis: formulas over symbolic working memories, and
// their search. A formula is in negation normal form over atoms on terms
// (an attribute of a symbolic object); quantifiers range over the objects
// of one input type and build their bodies on demand, so objects are
// created only when a formula needs one.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/analysis/wm.h"

namespace norm::analysis {

using ObjId = std::uint32_t;
inline constexpr ObjId kStateObject = 0;

struct Term {
  ObjId obj = 0;
  Index attr = 0;
  friend bool operator==(const Term&, const Term&) = default;
};

struct Atom {
  enum class Kind : std::uint8_t { Present, Absent, In, NotIn, Cmp, CmpTerm } kind = Kind::Present;
  Term a, b;
  Rel rel = Rel::Eq;          // Cmp, CmpTerm
  Value value;                // Cmp
  std::vector<Value> values;  // In, NotIn
  double offset = 0;          // CmpTerm: a rel b + offset
};

struct Node;
using NodeP = std::shared_ptr<const Node>;

struct Node {
  enum class Kind : std::uint8_t { True, False, Atom, And, Or, Exists, Forall } kind = Kind::True;
  Atom atom;
  std::vector<NodeP> kids;
  Index type = kNone;                    // Exists, Forall: the object type
  std::function<NodeP(ObjId)> body;      // Exists, Forall
};

NodeP mk_true();
NodeP mk_false();
NodeP mk_atom(Atom a);
NodeP mk_and(std::vector<NodeP> kids);
NodeP mk_or(std::vector<NodeP> kids);
NodeP mk_exists(Index type, std::function<NodeP(ObjId)> body);
NodeP mk_forall(Index type, std::function<NodeP(ObjId)> body);
NodeP negate(const NodeP& n);

// Lowers productions to formulas: "production `prod` has an instance".
// Derived attributes are replaced by the rules that compute them.
class Lowering {
 public:
  explicit Lowering(const Program& p) : p_(p) {}
  NodeP instance(Index prod) const;
  // The same for a production that is not in the program (a variant);
  // it must outlive the formula.
  NodeP instance_of(const Production& pr) const;
  // Set when a construct could not be lowered exactly (e.g. rules that
  // depend on themselves); the reason is kept.
  mutable std::vector<std::string> unknowns;

 private:
  struct ValRef {
    bool is_term = false;
    Term term;
    Value value;
  };
  struct Bind {
    std::vector<ObjId> obj;                 // object variables
    std::vector<std::optional<ValRef>> val; // value variables
  };
  using K = std::function<NodeP(const Bind&)>;

  NodeP conds(const Production& pr, const std::vector<Condition>& cs, std::size_t i, const Bind& b,
              const K& k, int depth) const;
  NodeP pattern(const Production& pr, const Pattern& pat, std::size_t ai, const Bind& b, const K& k,
                int depth) const;
  NodeP derived(const Production& pr, const Pattern& pat, std::size_t ai, const Bind& b, const K& k,
                int depth) const;
  // The constraints of `tests` on a value (a term or a constant); binds.
  NodeP value_tests(const Few<ValueTest>& tests, const ValRef& v, const Type& type, Bind& b) const;

  const Program& p_;
};

// The result of a search: a symbolic model turned into a working memory.
struct Model {
  WorkingMemory wm;
};

struct SolveResult {
  std::optional<Model> model;
  bool capped = false;  // some branch wanted more objects than allowed
};

// The constants each kind of value is compared with, from which the search
// builds finite value domains that are exact for order and equality tests:
// the constants, and enough points below, between and above them.
struct Domains {
  std::vector<Value> reals[7];  // by Dim, sorted
  std::vector<std::int64_t> ints;
  std::vector<std::string> strings;
  // When some condition tests ^previous-since: what the runtime
  // guarantees, which every search then also requires (^previous-since
  // present exactly when ^previous is, and never after ^time). Null else.
  NodeP previous_axiom;
};
Domains collect_domains(const Program& p);

// What the searches over one program and one Domains share: each given
// formula's quantifiers expanded over each set of objects, the value
// domains, and the atoms' masks over them. The pairwise analysis asks
// about each operator hundreds of times, and expanding (lowering the
// bodies) was half of each search. A search with a cache returns what one
// without it returns, step for step. The cache keeps every formula it has
// seen alive, so no address it holds is ever reused.
class SolveCache {
 public:
  SolveCache();
  ~SolveCache();
  SolveCache(const SolveCache&) = delete;
  SolveCache& operator=(const SolveCache&) = delete;
  struct Memo;
  std::unique_ptr<Memo> memo;
};

// Finds a working memory that satisfies every formula, with at most
// `max_objects` objects of each multiple input.
// `work` is the analysis' remaining budget of search steps, shared by all
// searches so that a run's extent does not depend on the machine.
SolveResult solve(const Program& p, const Domains& d, const std::vector<NodeP>& formulas,
                  int max_objects, long& work, SolveCache* cache = nullptr);

}  // namespace norm::analysis
