// norm_soar_compare BASE.norm...: a base in norm and its export in Soar 9.6,
// side by side on random perception frames (tests/unit/random_frames.h, the
// frames of the export's round-trip test), outputs compared at every cycle.
//
// The round-trip test reads the export back into norm; this runs it in Soar
// itself (embedded through SML, as bench/soar_bench.cc does), so it checks
// the export against the runtime it is for. Each frame is mirrored onto the
// input-link in the export's layout (docs/soar.md section 1): one
// identifier per object, by position within its input, created and
// destroyed as the frame's objects come and go; an attribute absent from
// the frame is absent from the input-link; `^time` and `^cycle` on the
// input-link. Built with norm_soar_bench (-DNORM_SOAR_HOME); prints, per
// base, the cycles whose outputs agree and the first that does not.
#include <sml_Client.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

#include "compiler/sema/compile.h"
#include "compiler/soar/export.h"
#include "norm/agent.h"
#include "norm/compile.h"
#include "runtime/network.h"
#include "tests/unit/random_frames.h"

namespace {

using namespace norm;

[[noreturn]] void die(const std::string& why) {
  std::fprintf(stderr, "norm_soar_compare: %s\n", why.c_str());
  std::exit(2);
}

// A value as the export writes it and Soar holds it.
std::string soar_text(const rt::Agent& a, const rt::Val& v) {
  switch (v.kind) {
    case rt::VKind::Real: return soar::soar_float(v.real);
    case rt::VKind::Int: return std::to_string(v.integer);
    case rt::VKind::Bool: return v.integer ? "true" : "false";
    default: return a.symbol_text(v);
  }
}

// The input-link kept in step with norm's frames.
class Mirror {
 public:
  explicit Mirror(sml::Agent* agent) : agent_(agent) {
    time_ = agent_->CreateFloatWME(agent_->GetInputLink(), "time", 0.0);
    cycle_ = agent_->CreateIntWME(agent_->GetInputLink(), "cycle", 0);
  }
  void apply(const rt::Frame& f, std::int64_t cycle) {
    agent_->Update(time_, f.time);
    agent_->Update(cycle_, cycle);
    std::map<std::string, std::size_t> count;
    for (const rt::Frame::Object& o : f.objects) {
      std::vector<Obj>& objs = inputs_[o.input];
      std::size_t i = count[o.input]++;
      if (i == objs.size()) objs.push_back({agent_->CreateIdWME(agent_->GetInputLink(), o.input.c_str()), {}});
      Obj& obj = objs[i];
      // What the object holds: a number or bool as a value, a symbol as text.
      std::map<std::string, std::pair<const rt::Val*, std::string>> want;
      for (const auto& [name, v] : o.attrs) want[name] = {&v, ""};
      for (const auto& [name, text] : o.symbols) want[name] = {nullptr, text};
      for (auto it = obj.attrs.begin(); it != obj.attrs.end();) {
        if (want.count(it->first)) {
          ++it;
          continue;
        }
        agent_->DestroyWME(it->second);
        it = obj.attrs.erase(it);
      }
      for (const auto& [name, w] : want) set(obj, name, w.first, w.second);
    }
    for (auto& [input, objs] : inputs_) {
      std::size_t keep = count[input];
      while (objs.size() > keep) {
        agent_->DestroyWME(objs.back().id);
        objs.pop_back();
      }
    }
  }

 private:
  struct Obj {
    sml::Identifier* id;
    std::map<std::string, sml::WMElement*> attrs;
  };
  // Numbers as floats and integers, everything else as symbols (a bool as
  // `true` or `false`, as the export tests it).
  void set(Obj& obj, const std::string& name, const rt::Val* v, std::string text) {
    bool real = v && v->kind == rt::VKind::Real, integer = v && v->kind == rt::VKind::Int;
    if (v && !real && !integer) text = v->integer ? "true" : "false";
    auto it = obj.attrs.find(name);
    if (it != obj.attrs.end()) {
      if (real) agent_->Update(it->second->ConvertToFloatElement(), v->real);
      else if (integer) agent_->Update(it->second->ConvertToIntElement(), v->integer);
      else agent_->Update(it->second->ConvertToStringElement(), text.c_str());
      return;
    }
    obj.attrs[name] = real      ? static_cast<sml::WMElement*>(agent_->CreateFloatWME(obj.id, name.c_str(), v->real))
                      : integer ? static_cast<sml::WMElement*>(agent_->CreateIntWME(obj.id, name.c_str(), v->integer))
                                : static_cast<sml::WMElement*>(agent_->CreateStringWME(obj.id, name.c_str(), text.c_str()));
  }
  sml::Agent* agent_;
  sml::FloatElement* time_;
  sml::IntElement* cycle_;
  std::map<std::string, std::vector<Obj>> inputs_;
};

// Differences are sorted by what docs/soar.md section 2 says may differ: a
// random choice, that is a draw among indifferent operators (different
// generators) or the match applied of an operator with several whose
// actions read their variables (Soar: one at random; norm: the oldest). A
// difference that begins at a choice is explained, and so is its run of
// differing cycles after it (an impasse keeps the outputs the choice set).
// In a base that remembers (memory, or conditions on `^previous` or
// `^previous-since`), a choice may show again at any later cycle, so there
// every difference after the run's first choice is explained. Any other
// difference is unexplained: the export and Soar disagree.
struct Result {
  std::size_t cycles = 0, agree = 0, after_choice = 0;
  std::string first_diff;
  bool refused = false;
  std::size_t unexplained() const { return cycles - agree - after_choice; }
};

bool reads_previous(const Program& p, const std::vector<Condition>& cs) {
  for (const Condition& c : cs) {
    if (reads_previous(p, c.conjunction)) return true;
    if (c.pattern.type != kStateType) continue;
    for (const AttrCondition& ac : c.pattern.attrs) {
      const std::string& name = p.types[kStateType].attrs[ac.attr].name;
      if (name == "previous" || name == "previous-since") return true;
    }
  }
  return false;
}

// Whether what an operator was chosen can matter after its cycle.
bool remembers(const Program& p) {
  for (const Attribute& a : p.types[kStateType].attrs)
    if (a.origin == AttrOrigin::Memory) return true;
  for (const Production& pr : p.productions)
    if (reads_previous(p, pr.conditions)) return true;
  return false;
}

// One base, `seeds` runs of `cycles` frames each.
Result compare(sml::Kernel* kernel, const std::string& path, std::uint64_t seeds, std::size_t cycles) {
  Result r;
  SourceManager sm;
  DiagnosticBag diags;
  std::optional<Program> p = compile_file(path, sm, diags);
  if (!p || diags.has_errors()) die(path + " does not compile");
  soar::Export ex;
  std::string stem = path.substr(path.find_last_of('/') + 1);
  if (!soar::export_soar(*p, stem, path, ex, diags)) {
    r.refused = true;  // a golden refusal (`on tie first`, a reserved name): nothing to run
    return r;
  }
  char file[] = "/tmp/norm-soar-compare-XXXXXX";
  int fd = mkstemp(file);
  if (fd < 0) die("no temporary file");
  close(fd);
  std::ofstream(file) << ex.productions;
  std::string error;
  rt::NetworkPtr net = rt::compile_norm(path, error);
  if (!net) die(error);
  std::vector<double> pool;
  for (const Production& pr : p->productions) test::constants(pr.conditions, pool);
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    rt::Agent norm_agent(net, {.seed = seed});
    sml::Agent* soar_agent = kernel->CreateAgent(("compare-" + std::to_string(seed)).c_str());
    for (std::string c : {std::string("watch 0"), std::string("soar stop-phase input"), "srand " + std::to_string(seed)})
      soar_agent->ExecuteCommandLine(c.c_str());
    soar_agent->SetBlinkIfNoChange(false);  // an unchanged value is no change, as in norm
    if (!soar_agent->LoadProductions(file, false)) die("Soar does not load the export of " + path);
    Mirror mirror(soar_agent);
    std::vector<std::string> defaults;
    for (std::uint32_t i = 0; i < norm_agent.output_count(); ++i)
      defaults.push_back(soar_text(norm_agent, norm_agent.outputs()[i]));
    test::Rng rng(seed * 7919);
    double time = 0;
    bool chose = false, carry = false;
    const bool memory = remembers(*p);
    for (std::size_t k = 0; k < cycles; ++k) {
      time += 0.25 * static_cast<double>(1 + rng.below(8));
      rt::Frame f = test::random_frame(*p, rng, pool, time);
      if (rt::Status s = norm_agent.set_frame(f); !s.ok()) die("norm refuses a frame: " + s.error);
      const rt::Decision& d = norm_agent.step();
      mirror.apply(f, static_cast<std::int64_t>(d.cycle));
      soar_agent->Commit();
      soar_agent->RunSelf(1);
      std::string a, b;
      sml::Identifier* ol = soar_agent->GetOutputLink();
      for (std::uint32_t i = 0; i < norm_agent.output_count(); ++i) {
        std::string name(norm_agent.output_name(i));
        a += " ^" + name + " " + soar_text(norm_agent, norm_agent.outputs()[i]);
        std::string got = defaults[i];
        if (sml::WMElement* w = ol ? ol->FindByAttribute(name.c_str(), 0) : nullptr)
          got = w->ConvertToFloatElement() ? soar::soar_float(w->ConvertToFloatElement()->GetValue())
                                           : w->GetValueAsString();
        b += " ^" + name + " " + got;
      }
      bool choice = d.outcome == rt::OutcomeKind::Indifferent ||
                    (d.selected != rt::kNoId && !d.bindings.empty() &&
                     norm_agent.instance_count(net->operators[d.selected]) > 1);
      chose = chose || choice;
      ++r.cycles;
      if (a == b) {
        ++r.agree;
        carry = false;
        continue;
      }
      if (choice || carry || (memory && chose)) {
        ++r.after_choice;
        carry = true;
        continue;
      }
      if (r.first_diff.empty()) {
        r.first_diff = "seed " + std::to_string(seed) + " cycle " + std::to_string(k) + ": norm (" +
                       rt::outcome_text(d.outcome) +
                       (d.selected != rt::kNoId ? " " + std::string(norm_agent.operator_name(d.selected)) : "") +
                       ")" + a + ", Soar" + b;
      }
    }
    kernel->DestroyAgent(soar_agent);
  }
  std::remove(file);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seeds = 6;
  std::size_t cycles = 300;
  std::vector<std::string> bases;
  for (int i = 1; i < argc; ++i) {
    std::string s = argv[i];
    if (s == "--seeds" && i + 1 < argc) seeds = std::strtoull(argv[++i], nullptr, 10);
    else if (s == "--cycles" && i + 1 < argc) cycles = std::strtoull(argv[++i], nullptr, 10);
    else if (!s.empty() && s[0] == '-') die("unknown option `" + s + "` (--seeds N, --cycles N, BASE.norm...)");
    else bases.push_back(s);
  }
  if (bases.empty() || seeds == 0 || cycles == 0)
    die("usage: norm_soar_compare [--seeds N] [--cycles N] BASE.norm...");
  sml::Kernel* kernel = sml::Kernel::CreateKernelInCurrentThread(true, sml::Kernel::kSuppressListener);
  if (kernel->HadError()) die(std::string("Soar: ") + kernel->GetLastErrorDescription());
  kernel->SetAutoCommit(false);
  int differ = 0;
  for (const std::string& b : bases) {
    Result r = compare(kernel, b, seeds, cycles);
    if (r.refused) {
      std::printf("%s: the export refuses it (see `norm export soar`): skipped\n", b.c_str());
      continue;
    }
    std::printf("%s: outputs agree in %zu of %zu cycles; differ after a random choice in %zu, otherwise in %zu%s%s\n",
                b.c_str(), r.agree, r.cycles, r.after_choice, r.unexplained(),
                r.first_diff.empty() ? "" : "; the first: ", r.first_diff.c_str());
    differ += r.unexplained() != 0;
  }
  kernel->Shutdown();
  delete kernel;
  return differ ? 1 : 0;
}
