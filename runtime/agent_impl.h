// The agent's insides, shared by agent.cc (input, cycle, apply) and
// explain.cc (why / why-not / preference chain).
#pragma once

#include <chrono>
#include <optional>

#include "norm/agent.h"
#include "runtime/decide.h"
#include "runtime/jit/jit.h"
#include "runtime/network.h"
#include "runtime/rete.h"

namespace norm::rt {

struct Agent::Impl final : MatchListener {
  struct Obj {
    std::uint32_t type = 0;
    bool live = false;
    WmeId link = kNil;                // (state ^input obj)
    std::vector<WmeId> attrs;         // by slot within the type; kNil: absent
    std::uint32_t next_free = kNil;
    // Counts the object's lives at this index: odd while live, so that an
    // InputRef made in one life is refused in the next.
    std::uint32_t generation = 0;
  };
  struct Derived {
    std::uint32_t slot;
    Val value;
    WmeId wme;
    std::uint32_t support;
  };
  struct Delta {
    std::uint32_t slot;
    Val value;
    int sign;
    std::uint32_t production;
  };

  Impl(NetworkPtr n, AgentOptions o);
  void on_match(std::uint32_t production, TokenId token, bool added) override;

  Status check_value(std::uint32_t slot, Val& v) const;
  Status check_target(ObjectId id, AttrRef a) const;
  [[gnu::always_inline]] inline WmeId* plain_update(ObjectId id, AttrRef a, const Val& v);
  [[gnu::always_inline]] inline void put_at(WmeId& w, std::uint32_t obj, std::uint32_t slot, const Val& v);
  [[gnu::noinline]] Status checked_set(ObjectId id, AttrRef a, const Val& value);
  [[gnu::noinline]] Status checked_ref_set(const InputRef& r, const Val& value);
  void put(std::uint32_t obj, std::uint32_t slot, const Val& v);  // no checks
  void put_state(std::uint32_t slot, const Val& v);               // put(0, ...), inline
  void take(std::uint32_t obj, std::uint32_t slot);
  std::uint32_t new_object(std::uint32_t type);
  void drop_object(std::uint32_t id);
  bool elaborate();
  void apply(std::uint32_t op, TokenId instance);
  std::uint64_t random();
  std::string object_name(std::uint32_t id) const;
  std::string wme_text(const Wme& w) const;

  NetworkPtr net;
  AgentOptions opts;
  std::uint64_t serial;  // this agent's, unique in the process (InputRef's owner)
  Rete rete;
  Decider decider;
  std::vector<Obj> objects;  // [0] is the state
  std::uint32_t free_obj = kNil;
  std::vector<std::vector<std::uint32_t>> by_type;  // live input objects in creation order
  std::vector<Derived> derived;
  std::vector<Delta> deltas, work;
  std::vector<std::uint32_t> op_count;     // by operator number: instances
  std::vector<std::uint32_t> proposed;     // operators with instances, unordered
  std::vector<std::uint32_t> proposed_pos; // by operator: position in `proposed`
  // `proposed` sorted, made anew only when it changed: a cycle that
  // proposes what the last one did neither sorts nor compares it (the
  // epoch counts the lists made; the decision knows its list by it).
  std::vector<std::uint32_t> sorted_proposed;
  bool proposed_dirty = true;
  std::uint64_t proposed_epoch = 0;
  std::vector<std::uint32_t> strings;      // runtime-interned string symbols beyond the network's
  std::vector<std::string> extra_symbols;
  Decision d;
  // The outputs live in the decision the step returns (one list, not a
  // copy made each cycle).
  std::vector<Val>& outputs = d.outputs;
  std::vector<Val> default_outputs;  // each output's value before an operator sets it
  // By operator, worked out once: whether an action writes memory, and the
  // variables a Decision's bindings name (bound, with a name), in order.
  std::vector<std::uint8_t> op_writes_memory;
  std::vector<std::uint32_t> op_named_first, op_named_vars;  // op_named_vars[op_named_first[op] .. [op + 1])
  void index_operators();
  std::vector<Val> action_values;  // apply(): scratch, by action of the applied operator
  std::vector<double> weights;
  // The operator in Soar's operator slot: the one selected last cycle, while
  // no impasse came between (kNoId: none). It stays selected while it is
  // among the winners (no new draw among indifferent ones), as Soar's
  // consistency check keeps it.
  std::uint32_t holding = kNoId;
  std::uint32_t time_slot = kNil, cycle_slot = kNil;
  // ^previous and ^previous-since (kNil: the program has no operators);
  // previous_value[op]: the operator's value in ^previous's enum.
  std::uint32_t previous_slot = kNil, since_slot = kNil, previous_op = kNil;
  std::vector<std::int64_t> previous_value;
  void find_previous_slots();
  void note_applied(std::uint32_t op);
  double time = 0;
  bool time_set = false;
  std::uint64_t cycle = 0, rng;
  std::string elaboration_error;
  std::unique_ptr<Jit> jit;  // AgentOptions::jit
  std::string jit_error;
};

}  // namespace norm::rt
