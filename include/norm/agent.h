// The embedding API: load a compiled norm program, create agents, feed them
// perception, step the decision cycle, read the navigator settings and ask
// why. No global state: agents are independent, each owns its working
// memory; one agent is used by one thread at a time (thread-compatible).
// Networks are immutable and shared by any number of agents and threads.
//
// Example (compiled and run as a test: tests/header_example.cmake):
//   std::string error;
//   norm::rt::NetworkPtr net = norm::rt::compile_norm("norms/social-speed.norm", error);
//   if (!net) return std::fprintf(stderr, "%s", error.c_str()), 1;  // or load_normc("x.normc", error)
//   norm::rt::Agent agent(net);
//   norm::rt::AttrRef distance = agent.attr("agent", "distance");
//   norm::rt::AttrRef topology = agent.attr("environment", "topology");
//   norm::rt::ObjectId env, person;
//   agent.add_object("environment", &env);
//   agent.add_object("agent", &person);
//   agent.set(env, topology, agent.enum_value(topology, "open"));
//   agent.set(person, agent.attr("agent", "target"), norm::rt::Val::boolean(true));
//   agent.set(person, distance, norm::rt::Val::real_(6.0));  // SI units: metres
//   const norm::rt::Decision& d = agent.step();
//   std::printf("%s\n", d.selected == norm::rt::kNoId ? "impasse" : std::string(agent.operator_name(d.selected)).c_str());
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "norm/value.h"

namespace norm::rt {

struct Network;
class Rete;
class Decider;

// An error as a value: ok() when empty.
struct Status {
  std::string error;
  bool ok() const { return error.empty(); }
  static Status fail(std::string e) { return Status{std::move(e)}; }
};

// A program, loaded and validated, shared by any number of agents.
using NetworkPtr = std::shared_ptr<const Network>;
// Reads a `.normc` file (see runtime/normc.h); nullptr and `error` set when
// it is missing, truncated, corrupted or of another version.
NetworkPtr load_normc(const std::string& path, std::string& error);
NetworkPtr load_normc_bytes(const std::vector<std::uint8_t>& bytes, std::string& error);

struct AgentOptions {
  std::uint64_t seed = 1;                // selection among indifferent operators
  std::uint32_t max_elaborations = 100;  // rule waves per phase before "runaway rules"
  bool timing = true;                    // fill Decision::nanos (two clock reads a cycle)
  bool jit = false;  // native code for the network's tests (when the build has the JIT)
  // Joins on an object variable look up the tokens waiting for the element's
  // object instead of scanning their memory (the same matches; off: the
  // plain scan, for comparison).
  bool beta_index = true;
  // A change of value finds the alpha memories it flips in a table of the
  // attribute's constants (a bit per memory) instead of testing the
  // memories whose constants lie between the old and the new value (the
  // same matches, in the same order; off: the tests, for comparison and so
  // that the JIT's alpha code decides).
  bool flip_tables = true;
};

using ObjectId = std::uint32_t;
inline constexpr std::uint32_t kNoId = 0xffffffffu;

// An attribute resolved once by name, then used on every update.
struct AttrRef {
  std::uint32_t slot = kNoId;
  bool valid() const { return slot != kNoId; }
};

// One attribute of one input object, checked once by Agent::input_ref:
// a set through it checks that the object is still the one it was made
// for and the value, and skips the object and schema lookups a set by id
// and AttrRef makes on every call (an embedding's per-cycle updates). It
// goes stale when its object is removed (even if a new object takes the
// id): a set through it then fails as on a removed object. A reference
// belongs to the agent that made it; another agent refuses it.
class InputRef {
 public:
  bool valid() const { return agent_ != 0; }

 private:
  friend class Agent;
  std::uint64_t agent_ = 0;  // the agent's serial (0: made by no agent)
  ObjectId object_ = 0;
  std::uint32_t generation_ = 0;  // the object's when the reference was made
  std::uint32_t slot_ = kNoId, local_ = 0;
  std::uint32_t aux_ = 0, n_values_ = 0;  // an enum attribute's enum and its number of values
  VKind kind_ = VKind::None;  // the attribute's; None for a unique one (a set takes every check)
};

enum class OutcomeKind : std::uint8_t { Selected, Indifferent, Tie, Conflict, ConstraintFailure, None };
const char* outcome_text(OutcomeKind k);

struct Binding {
  std::string_view name;  // the variable, without <>
  Val value;
};

struct Decision {
  std::uint64_t cycle = 0;
  OutcomeKind outcome{};
  std::uint32_t selected = kNoId;  // operator number applied this cycle, kNoId if none
  // An impasse policy decided this cycle's outputs: `on tie first` chose,
  // `on none BEHAVIOR` set them, or keep-previous (written, or the default
  // of tie and conflict) kept them. False without an impasse, for a none
  // impasse with no `on none`, for `error` policies and constraint failures.
  bool by_policy = false;
  std::vector<std::uint32_t> candidates;  // operators proposed, by number
  std::vector<std::uint32_t> involved;    // impasse: the tied / conflicting / required ones
  std::vector<Binding> bindings;          // the selected instance's variables
  std::vector<Val> outputs;               // by output index, after apply
  std::vector<std::uint32_t> fired;       // rules (production indices) that fired
  std::string error;                      // runaway rules, `on ... error`
  std::uint64_t nanos = 0;                // time spent in step()
  bool impasse() const;
};

// A whole perception frame, by names (the JSON path). Objects of one input
// keep their identity by position: the i-th `agent` of this frame updates
// the i-th of the previous one.
struct Frame {
  struct Object {
    std::string input;
    std::vector<std::pair<std::string, Val>> attrs;  // enum values as Val::string(symbol) are resolved
    std::vector<std::pair<std::string, std::string>> symbols;  // enum or string attributes by text
  };
  std::vector<Object> objects;
  double time = -1;  // seconds; < 0: keep counting cycles
};

class Agent {
 public:
  explicit Agent(NetworkPtr net, AgentOptions opts = {});
  ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  const Network& network() const;

  // Schema lookups (kNoId / invalid when absent).
  std::uint32_t input(std::string_view name) const;
  AttrRef attr(std::string_view input, std::string_view attr) const;
  std::uint32_t output(std::string_view name) const;
  std::uint32_t operator_number(std::string_view name) const;
  std::string_view operator_name(std::uint32_t op) const;
  std::string_view output_name(std::uint32_t out) const;
  // What an attribute holds (VKind::None when `a` is invalid), and the
  // kind of an output.
  VKind attr_kind(AttrRef a) const;
  VKind output_kind(std::uint32_t out) const;
  std::uint32_t operator_count() const;
  std::uint32_t output_count() const;
  // An enum value of an attribute by its name (Val::none() when unknown).
  Val enum_value(AttrRef a, std::string_view name) const;
  // The name of an enum value or the text of a string; "" for other values.
  std::string symbol_text(const Val& v) const;
  Val string_value(std::string_view text);
  std::string format(const Val& v, AttrRef a) const;
  std::string format_output(std::uint32_t out) const;

  // Input objects. Every call checks the schema; numbers must be finite.
  Status add_object(std::string_view input, ObjectId* out);
  Status remove_object(ObjectId id);
  Status set(ObjectId id, AttrRef a, const Val& v);
  Status unset(ObjectId id, AttrRef a);
  // A reference to attribute `a` of object `id` (the checks of set), then
  // updates through it: the same effect and errors as set(id, a, v).
  Status input_ref(ObjectId id, AttrRef a, InputRef* out) const;
  Status set(const InputRef& r, const Val& v);
  // Replaces the whole perception; an invalid frame changes nothing.
  Status set_frame(const Frame& f);
  void set_time(double seconds);

  // One decision cycle: elaborate, propose, decide, apply.
  const Decision& step();
  const Decision& last() const;
  const std::vector<Val>& outputs() const;

  // Explanations of the current working memory (after the last step).
  std::string why(std::string_view op) const;      // matched, or the first failing condition
  std::string why_not(std::string_view op) const;  // same text; named for the CLI
  std::string preference_chain() const;            // how the last winner won
  std::string working_memory() const;              // every element, by timetag

  // Instances (complete matches) of production p (index in the network).
  std::uint32_t instance_count(std::uint32_t production) const;
  // Counters for tests and benchmarks.
  std::uint32_t live_elements() const;
  std::uint32_t live_tokens() const;
  std::uint64_t token_activity() const;  // partial matches made + deleted so far
  std::uint64_t alpha_tests() const;     // alpha memories' constant tests run so far
  // With AgentOptions::jit: "" when compiled, else why the agent interprets.
  const std::string& jit_error() const;
  std::size_t jit_compiled() const;        // alpha memories running native code
  std::size_t jit_compiled_joins() const;  // join nodes running native code
  double jit_compile_ms() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace norm::rt
