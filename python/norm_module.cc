// The Python module `norm`: the public API (norm/agent.h, norm/compile.h)
// for Python programs, as the thesis's robot code used Soar through
// pysoarlib. Values cross as Python's own types: numbers in SI units,
// enum values and strings as str, bools as bool.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "norm/agent.h"
#include "norm/compile.h"

namespace py = pybind11;
using namespace norm::rt;

namespace {

// The exceptions: norm.Error, and its kinds.
struct CompileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct PerceptionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A loaded network; Python holds it by value (a shared pointer inside).
struct PyNetwork {
  NetworkPtr net;
  std::vector<std::string> operators, outputs;
  explicit PyNetwork(NetworkPtr n) : net(std::move(n)) {
    Agent a(net, AgentOptions{.seed = 1, .max_elaborations = 100, .timing = false, .jit = false});
    for (std::uint32_t i = 0; i < a.operator_count(); ++i) operators.emplace_back(a.operator_name(i));
    for (std::uint32_t i = 0; i < a.output_count(); ++i) outputs.emplace_back(a.output_name(i));
  }
};

PyNetwork compile_path(const std::string& path) {
  std::string error;
  NetworkPtr net;
  {
    py::gil_scoped_release unlocked;  // compiling is thread-safe (norm/compile.h)
    net = compile_norm(path, error);
  }
  if (!net) throw CompileError(error);
  return PyNetwork(net);
}

PyNetwork compile_text(const std::string& text, const std::string& name) {
  std::string error;
  NetworkPtr net;
  {
    py::gil_scoped_release unlocked;
    net = compile_norm_source(name, text, error);
  }
  if (!net) throw CompileError(error);
  return PyNetwork(net);
}

PyNetwork load_path(const std::string& path) {
  std::string error;
  NetworkPtr net = load_normc(path, error);
  if (!net) throw CompileError(error);
  return PyNetwork(net);
}

PyNetwork load_data(const py::bytes& data) {
  std::string s = data;
  std::vector<std::uint8_t> bytes(s.begin(), s.end());
  std::string error;
  NetworkPtr net = load_normc_bytes(bytes, error);
  if (!net) throw CompileError(error);
  return PyNetwork(net);
}

std::vector<NormTest> run_tests(const std::string& path) {
  std::vector<NormTest> results;
  std::string error;
  bool ok;
  {
    py::gil_scoped_release unlocked;
    ok = test_norm(path, results, error);
  }
  if (!ok) throw CompileError(error);
  return results;
}

// One cycle's decision, as plain Python data (copied: it outlives the step).
struct PyDecision {
  std::uint64_t cycle = 0;
  std::string outcome;
  py::object selected = py::none();
  bool by_policy = false, impasse = false;
  std::vector<std::string> candidates, involved;
  py::dict bindings, outputs;
  std::string error;
  std::uint64_t nanos = 0;
};

class PyAgent {
 public:
  PyAgent(const PyNetwork& n, std::uint64_t seed, bool jit)
      : net_(n), agent_(n.net, AgentOptions{.seed = seed, .max_elaborations = 100, .timing = true, .jit = jit}) {}

  ObjectId add(const std::string& input, const py::dict& attrs, const py::kwargs& kw) {
    std::lock_guard<std::mutex> lock(mu_);
    ObjectId id = kNoId;
    check(agent_.add_object(input, &id));
    inputs_[id] = input;
    set_all(id, attrs, kw);
    return id;
  }

  void set(ObjectId id, const py::dict& attrs, const py::kwargs& kw) {
    std::lock_guard<std::mutex> lock(mu_);
    set_all(id, attrs, kw);
  }

  void unset(ObjectId id, const std::string& name) {
    std::lock_guard<std::mutex> lock(mu_);
    check(agent_.unset(id, ref(id, name)));
  }

  void remove(ObjectId id) {
    std::lock_guard<std::mutex> lock(mu_);
    check(agent_.remove_object(id));
    inputs_.erase(id);
  }

  void set_frame(const py::dict& frame) {
    Frame f = to_frame(frame);
    std::lock_guard<std::mutex> lock(mu_);
    check(agent_.set_frame(f));
    inputs_.clear();  // a frame's objects are reached through the frame
  }

  void set_time(double seconds) {
    std::lock_guard<std::mutex> lock(mu_);
    agent_.set_time(seconds);
  }

  PyDecision step() {
    {
      py::gil_scoped_release unlocked;  // the cycle runs without the GIL
      std::lock_guard<std::mutex> lock(mu_);
      agent_.step();
    }
    std::lock_guard<std::mutex> lock(mu_);
    return decision(agent_.last());
  }

  py::dict outputs() {
    std::lock_guard<std::mutex> lock(mu_);
    return outputs_of(agent_.outputs());
  }

  std::string why(const std::string& op) { return explain(op, false); }
  std::string why_not(const std::string& op) { return explain(op, true); }
  std::string preference_chain() {
    std::lock_guard<std::mutex> lock(mu_);
    return agent_.preference_chain();
  }
  std::string working_memory() {
    std::lock_guard<std::mutex> lock(mu_);
    return agent_.working_memory();
  }
  const PyNetwork& network() const { return net_; }

 private:
  static void check(const Status& s) {
    if (!s.ok()) throw PerceptionError(s.error);
  }

  std::string explain(const std::string& op, bool negative) {
    std::lock_guard<std::mutex> lock(mu_);
    if (agent_.operator_number(op) == kNoId) throw PerceptionError("unknown operator `" + op + "`");
    return negative ? agent_.why_not(op) : agent_.why(op);
  }

  AttrRef ref(ObjectId id, const std::string& name) const {
    auto it = inputs_.find(id);
    if (it == inputs_.end()) throw PerceptionError("no object " + std::to_string(id) + " (add() made none)");
    AttrRef a = agent_.attr(it->second, name);
    if (!a.valid()) throw PerceptionError("`" + it->second + "` has no attribute ^" + name);
    return a;
  }

  // A Python value as the attribute's value: str names an enum value or is
  // a string; bool, int and float are checked against the schema by set().
  Val value(AttrRef a, const std::string& name, const py::handle& v) {
    if (py::isinstance<py::bool_>(v)) return Val::boolean(v.cast<bool>());
    if (py::isinstance<py::int_>(v)) return Val::int_(v.cast<std::int64_t>());
    if (py::isinstance<py::float_>(v)) return Val::real_(v.cast<double>());
    if (py::isinstance<py::str>(v)) {
      std::string text = v.cast<std::string>();
      if (agent_.attr_kind(a) == VKind::Enum) {
        Val e = agent_.enum_value(a, text);
        if (e.kind == VKind::None) throw PerceptionError("^" + name + ": `" + text + "` is not a value of its enum");
        return e;
      }
      return agent_.string_value(text);
    }
    throw PerceptionError("^" + name + ": a " + std::string(py::str(py::type::of(v).attr("__name__"))) +
                          " is not a value (bool, int, float or str)");
  }

  void set_one(ObjectId id, const std::string& name, const py::handle& v) {
    AttrRef a = ref(id, name);
    if (v.is_none()) return check(agent_.unset(id, a));
    Status s = agent_.set(id, a, value(a, name, v));
    if (!s.ok()) throw PerceptionError(s.error);
  }

  // Keyword names may use '_' for the language's '-' (max_speed: ^max-speed).
  void set_all(ObjectId id, const py::dict& attrs, const py::kwargs& kw) {
    for (auto [k, v] : attrs) set_one(id, py::str(k), v);
    for (auto [k, v] : kw) {
      std::string name = py::str(k);
      auto it = inputs_.find(id);
      if (it != inputs_.end() && !agent_.attr(it->second, name).valid())
        for (char& c : name)
          if (c == '_') c = '-';
      set_one(id, name, v);
    }
  }

  static void add_attrs(Frame::Object& o, const py::dict& d) {
    for (auto [k, v] : d) {
      std::string name = py::str(k);
      if (py::isinstance<py::bool_>(v)) o.attrs.emplace_back(name, Val::boolean(v.cast<bool>()));
      else if (py::isinstance<py::int_>(v)) o.attrs.emplace_back(name, Val::int_(v.cast<std::int64_t>()));
      else if (py::isinstance<py::float_>(v)) o.attrs.emplace_back(name, Val::real_(v.cast<double>()));
      else if (py::isinstance<py::str>(v)) o.symbols.emplace_back(name, v.cast<std::string>());
      else if (!v.is_none())
        throw PerceptionError(o.input + " ^" + name + ": a " + std::string(py::str(py::type::of(v).attr("__name__"))) +
                              " is not a value (bool, int, float or str)");
    }
  }

  // {"time": t, "environment": {...}, "agent": [{...}, ...]}: the JSON frame
  // of `norm run --facts`, as Python data.
  static Frame to_frame(const py::dict& frame) {
    Frame f;
    for (auto [k, v] : frame) {
      std::string key = py::str(k);
      if (key == "time") {
        f.time = v.cast<double>();
        if (!(f.time >= 0)) throw PerceptionError("frame: \"time\" must be a number >= 0");
        continue;
      }
      auto one = [&](const py::handle& obj) {
        if (!py::isinstance<py::dict>(obj)) throw PerceptionError("frame: \"" + key + "\" wants an object (a dict)");
        Frame::Object o;
        o.input = key;
        add_attrs(o, obj.cast<py::dict>());
        f.objects.push_back(std::move(o));
      };
      if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v))
        for (py::handle obj : v) one(obj);
      else
        one(v);
    }
    return f;
  }

  py::object py_value(const Val& v) const {
    switch (v.kind) {
      case VKind::None: return py::none();
      case VKind::Bool: return py::bool_(v.integer != 0);
      case VKind::Int: return py::int_(v.integer);
      case VKind::Real: return py::float_(v.real);
      case VKind::Enum:
      case VKind::String: return py::str(agent_.symbol_text(v));
      case VKind::Object: return py::int_(v.integer);
    }
    return py::none();
  }

  py::dict outputs_of(const std::vector<Val>& vals) const {
    py::dict d;
    for (std::uint32_t i = 0; i < vals.size(); ++i) d[py::str(std::string(agent_.output_name(i)))] = py_value(vals[i]);
    return d;
  }

  std::vector<std::string> names(const std::vector<std::uint32_t>& ops) const {
    std::vector<std::string> out;
    for (std::uint32_t o : ops) out.emplace_back(agent_.operator_name(o));
    return out;
  }

  PyDecision decision(const Decision& d) const {
    PyDecision p;
    p.cycle = d.cycle;
    p.outcome = outcome_text(d.outcome);
    if (d.selected != kNoId) p.selected = py::str(std::string(agent_.operator_name(d.selected)));
    p.by_policy = d.by_policy;
    p.impasse = d.impasse();
    p.candidates = names(d.candidates);
    p.involved = names(d.involved);
    for (const Binding& b : d.bindings) p.bindings[py::str(std::string(b.name))] = py_value(b.value);
    p.outputs = outputs_of(d.outputs);
    p.error = d.error;
    p.nanos = d.nanos;
    return p;
  }

  PyNetwork net_;
  Agent agent_;
  std::map<ObjectId, std::string> inputs_;  // objects made by add(), by id: their input
  std::mutex mu_;                           // step() runs without the GIL
};

}  // namespace

PYBIND11_MODULE(norm, m) {
  m.doc() =
      "norm: social norms for mobile robots. Compile a .norm file, make an agent, give it\n"
      "perception and step its decision cycle; the outputs reconfigure the navigator.\n\n"
      "    net = norm.compile('norms/social-speed.norm')\n"
      "    agent = norm.Agent(net)\n"
      "    agent.set_frame({'environment': {'topology': 'open', 'density': 'sparse'},\n"
      "                     'agent': [{'id': 1, 'target': True, 'interaction': 'following',\n"
      "                                'distance': 6.0}]})\n"
      "    d = agent.step()   # d.selected == 'pursuit', d.outputs['max-speed'] == 1.0\n\n"
      "Numbers are in SI units (m, s, m/s, rad); enum values are str.";
  py::object base = py::exception<std::runtime_error>(m, "Error");
  base.attr("__doc__") = "Any error of norm: the message is the diagnostic text.";
  py::register_exception<CompileError>(m, "CompileError", base)
      .attr("__doc__") = "The norm file does not compile (or the .normc does not load): every error, located.";
  py::register_exception<PerceptionError>(m, "PerceptionError", base)
      .attr("__doc__") = "Perception the schema refuses (unknown input or attribute, wrong kind of value).";

  py::class_<PyNetwork>(m, "Network", "A compiled norm program; any number of agents share it.")
      .def_readonly("operators", &PyNetwork::operators, "The operators' names, by number.")
      .def_readonly("outputs", &PyNetwork::outputs, "The outputs' names (the navigator's settings).")
      .def("__repr__", [](const PyNetwork& n) {
        return "<norm.Network: " + std::to_string(n.operators.size()) + " operators, " +
               std::to_string(n.outputs.size()) + " outputs>";
      });

  m.def("compile", &compile_path, py::arg("path"),
        "Compile a .norm file (its imports and the stdlib included). Raises CompileError with every "
        "error as 'file:line:col: error: ...'. Safe from several threads; releases the GIL.");
  m.def("compile_source", &compile_text, py::arg("text"), py::arg("name") = "<string>",
        "Compile norm source text; `name` stands for the file in messages.");
  m.def("load", &load_path, py::arg("path"), "Load a .normc file that `norm build` wrote.");
  m.def("load_bytes", &load_data, py::arg("data"), "Load a .normc network from bytes.");

  py::class_<NormTest>(m, "TestResult", "The outcome of one `test` block.")
      .def_readonly("name", &NormTest::name)
      .def_readonly("passed", &NormTest::passed)
      .def_readonly("failure", &NormTest::failure, "'file:line:col: expected ...' when it failed, else ''")
      .def("__repr__", [](const NormTest& t) {
        return "<norm.TestResult " + t.name + (t.passed ? ": passed>" : ": FAILED>");
      });
  m.def("test", &run_tests, py::arg("path"),
        "Run the `test` blocks of a .norm file; a list of TestResult. Raises CompileError when it does not "
        "compile.");

  py::class_<PyDecision>(m, "Decision", "One decision cycle: what was selected, why, and the outputs after it.")
      .def_readonly("cycle", &PyDecision::cycle)
      .def_readonly("outcome", &PyDecision::outcome,
                    "'selected', 'indifferent', 'tie', 'conflict', 'constraint-failure' or 'none'")
      .def_readonly("selected", &PyDecision::selected, "The operator applied this cycle, or None")
      .def_readonly("by_policy", &PyDecision::by_policy, "Chosen or set by an impasse policy (`on ...`)")
      .def_readonly("impasse", &PyDecision::impasse)
      .def_readonly("candidates", &PyDecision::candidates, "The operators proposed")
      .def_readonly("involved", &PyDecision::involved, "In an impasse: the tied, conflicting or required ones")
      .def_readonly("bindings", &PyDecision::bindings, "The selected instance's variables")
      .def_readonly("outputs", &PyDecision::outputs, "Every output after apply, by name")
      .def_readonly("error", &PyDecision::error, "Runaway rules or an `on ... error` policy; '' otherwise")
      .def_readonly("nanos", &PyDecision::nanos, "Time spent in the cycle")
      .def("__repr__", [](const PyDecision& d) {
        return "<norm.Decision cycle " + std::to_string(d.cycle) + ": " +
               (d.selected.is_none() ? d.outcome : std::string(py::str(d.selected))) + ">";
      });

  py::class_<PyAgent>(m, "Agent",
                      "An agent: its own working memory over a Network. One thread at a time uses it (calls from "
                      "several threads are serialized).")
      .def(py::init<const PyNetwork&, std::uint64_t, bool>(), py::arg("network"), py::arg("seed") = 1,
           py::arg("jit") = false, "seed: selection among indifferent operators; jit: native code (LLVM builds)")
      .def("add", &PyAgent::add, py::arg("input"), py::arg("attrs") = py::dict(),
           "Add an object of an input (e.g. 'agent') and set its attributes; returns its id. Attributes by a "
           "dict or as keywords ('_' stands for '-').")
      .def("set", &PyAgent::set, py::arg("object"), py::arg("attrs") = py::dict(),
           "Set attributes of an object that add() made; None unsets one.")
      .def("unset", &PyAgent::unset, py::arg("object"), py::arg("attr"))
      .def("remove", &PyAgent::remove, py::arg("object"))
      .def("set_frame", &PyAgent::set_frame, py::arg("frame"),
           "Replace the whole perception with a frame: {'time': s, 'environment': {...}, 'agent': [{...}]}, "
           "as `norm run --facts` reads it. An invalid frame changes nothing.")
      .def("set_time", &PyAgent::set_time, py::arg("seconds"))
      .def("step", &PyAgent::step, "One decision cycle (elaborate, propose, decide, apply); releases the GIL.")
      .def_property_readonly("outputs", &PyAgent::outputs, "The outputs now, by name")
      .def_property_readonly("network", &PyAgent::network)
      .def("why", &PyAgent::why, py::arg("operator"),
           "Whether the operator matched on the last cycle, or its first failing condition")
      .def("why_not", &PyAgent::why_not, py::arg("operator"), "The same text (the name the CLI uses)")
      .def("preference_chain", &PyAgent::preference_chain, "How the last winner won")
      .def("working_memory", &PyAgent::working_memory, "Every element, by timetag");
}
