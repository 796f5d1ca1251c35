#include "tools/norm/runtime_commands.h"

#include "tools/norm/paths.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <set>

#include "compiler/diag/printable.h"
#include "compiler/diag/render.h"
#include "compiler/diag/suggest.h"
#include "compiler/rete/build_network.h"
#include "compiler/rete/lower.h"
#include "compiler/rete/norm_tests.h"
#include "runtime/dump.h"
#include "runtime/network.h"
#include "runtime/normc.h"
#include "tools/norm/facts.h"
#include "tools/norm/json.h"
#include "tools/norm/line_reader.h"
#include "tools/norm/norm_source.h"

namespace norm::cli {
namespace {

// Compiles (or loads) and prints the diagnostics; nullptr on failure.
BuiltNetwork load(const std::string& file, const std::string& stdlib_dir) {
  SourceManager sm;
  DiagnosticBag diags;
  CompileOptions opts;
  opts.stdlib_dir = stdlib_dir;
  std::string error;
  if (std::string e = not_norm_source(file, true); !e.empty()) return fmt::print(stderr, "{}", e), BuiltNetwork{};
  BuiltNetwork b;
  if (is_stdin(file)) {
    b.program = compile_arg(file, sm, diags, opts);
    if (b.program) b.network = std::make_shared<const rt::Network>(lower(*b.program, &sm));
    else error = "<stdin>: the program has errors";
  } else {
    b = build_network(file, sm, diags, error, opts);
  }
  bool color = isatty(fileno(stderr)) && std::getenv("NO_COLOR") == nullptr;
  for (const Diagnostic& d : diags.all())
    if (d.severity == Severity::Error) fmt::print(stderr, "{}", render_text(d, sm, color));
  if (!b.network) fmt::print(stderr, "norm: error: {}\n", error);
  return b;
}

std::string outputs_text(const rt::Agent& a, const rt::Decision& d) {
  std::string out;
  for (std::uint32_t o = 0; o < d.outputs.size(); ++o) {
    const rt::Network& n = a.network();
    out += fmt::format("{}{}={}", out.empty() ? "" : " ", a.output_name(o), n.format(d.outputs[o], n.outputs[o].dim));
  }
  return out;
}

std::string json_val(const rt::Agent& a, const rt::Val& v) {
  switch (v.kind) {
    case rt::VKind::Bool: return v.integer ? "true" : "false";
    case rt::VKind::Int: return std::to_string(v.integer);
    case rt::VKind::Real: return fmt::format("{}", v.real);
    case rt::VKind::Enum:
    case rt::VKind::String: {
      std::string s = a.format(v, {});
      if (v.kind == rt::VKind::String && s.size() >= 2) s = s.substr(1, s.size() - 2);
      return json_quote(s);
    }
    default: return "null";
  }
}

}  // namespace

int run_build(const BuildArgs& args) {
  BuiltNetwork b = load(args.file, args.stdlib_dir);
  if (!b.network) return 1;
  std::vector<std::uint8_t> bytes = rt::write_normc(*b.network);
  std::string out = args.out;
  if (out.empty()) {
    out = args.file;
    if (out.size() > 5 && out.compare(out.size() - 5, 5, ".norm") == 0) out.resize(out.size() - 5);
    out += ".normc";
  }
  if (std::string e = refuse_overwrite(out, "-o", {args.file}); !e.empty()) return fmt::print(stderr, "{}", e), 1;
  if (is_stdin(args.file) && args.out.empty())
    return fmt::print(stderr, "norm: error: the source is standard input: name the .normc file with -o\n"), 2;
  if (std::string e = write_atomically(out, std::string(bytes.begin(), bytes.end())); !e.empty())
    return fmt::print(stderr, "norm: error: {}\n", e), 1;
  if (b.network->operators.empty())
    fmt::print(stderr, "norm: warning: {} has no operators: the network never selects anything (is it a "
                       "module to import?)\n", args.file);
  rt::NetworkStats s = rt::stats(*b.network);
  fmt::print("{}: {} bytes ({} productions, {} alpha memories, {} nodes of which {} shared)\n", out, bytes.size(),
             s.productions, s.alpha, s.nodes, s.shared);
  return 0;
}

int dump_rete(const std::string& file, const std::string& format, const std::string& stdlib_dir) {
  BuiltNetwork b = load(file, stdlib_dir);
  if (!b.network) return 1;
  fmt::print("{}", format == "dot" ? rt::dump_dot(*b.network) : rt::dump_text(*b.network));
  return 0;
}

int run_run(const RunArgs& args) {
  if (is_stdin(args.file) && is_stdin(args.facts))
    return fmt::print(stderr, "norm: error: the norm file and --facts cannot both be standard input\n"), 2;
  BuiltNetwork b = load(args.file, args.stdlib_dir);
  if (!b.network) return 1;
  rt::AgentOptions ao;
  ao.seed = args.seed;
  ao.jit = args.jit;
  rt::Agent agent(b.network, ao);
  if (args.jit && !agent.jit_error().empty())
    fmt::print(stderr, "norm: warning: --jit: {}; the network is interpreted\n", agent.jit_error());
  else if (args.jit)
    fmt::print(stderr,
               "norm: jit: {} of {} alpha memories and {} join nodes in native code, compiled in "
               "{:.1f} ms\n",
               agent.jit_compiled(), agent.network().alpha.size(), agent.jit_compiled_joins(),
               agent.jit_compile_ms());
  for (const std::string& e : args.explain)
    if (agent.network().find_production(e) == rt::kNil) {
      std::vector<std::string> names;
      for (const rt::Production& pr : agent.network().productions) names.push_back(agent.network().sym(pr.name));
      fmt::print(stderr, "norm: error: --explain: no operator or rule named `{}`{}\n", e, did_you_mean(e, names));
      return 2;
    }
  FactLimits limits;
  LineReader in;
  if (std::string e = in.open(args.facts, limits.max_line_bytes); !e.empty())
    return fmt::print(stderr, "norm: error: {}\n", e), 1;
  JsonLimits jl;
  jl.max_bytes = limits.max_line_bytes;
  bool jsonl = args.format == "jsonl";
  std::string line;
  JsonLines frames(jl);
  int frame_errors = 0, runtime_errors = 0;
  FrameOptions fopts;
  fopts.ignore_unknown = args.ignore_unknown;
  std::vector<std::string> ignored;
  std::set<std::string> warned;  // --ignore-unknown: each key once
  double time = -1;              // the perception's time, once a frame gives one
  while (true) {
    LineReader::Next next = in.next(line);
    if (next == LineReader::Next::End) break;
    if (next == LineReader::Next::Error) return fmt::print(stderr, "norm: error: {}\n", in.error()), 1;
    std::size_t lineno = in.line_number();
    bool too_long = next == LineReader::Next::TooLong;
    if (!too_long && line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string error;
    rt::Frame f;
    ignored.clear();
    bool ok = !too_long && frames.parse(line, error) &&
              to_frame(frames.value(), agent, f, error, limits, fopts, &ignored);
    if (too_long) error = fmt::format("the line is over the limit of {} bytes for one frame", limits.max_line_bytes);
    for (const std::string& key : ignored)
      if (warned.insert(key).second)
        fmt::print(stderr, "{}:{}: warning: `{}` is not in the schema: ignored (--ignore-unknown; said once)\n",
                   args.facts, lineno, printable(key, false));
    if (ok && f.time >= 0 && f.time < time) {
      ok = false;
      error = fmt::format("the time goes back: {} s, after {} s in an earlier frame", f.time, time);
    }
    if (ok) {
      rt::Status st = agent.set_frame(f);
      if (!st.ok()) ok = false, error = printable(st.error, false);
    }
    if (ok && f.time >= 0) time = f.time;
    if (!ok) {
      ++frame_errors;
      fmt::print(stderr, "{}:{}: error: {} (the frame is skipped; the cycle runs on the previous perception)\n",
                 args.facts, lineno, error);
    }
    const rt::Decision& d = agent.step();
    if (!d.error.empty()) {
      ++runtime_errors;
      fmt::print(stderr, "{}:{}: runtime error: {}\n", args.facts, lineno, d.error);
    }
    auto names = [&](const std::vector<std::uint32_t>& ops, bool json) {
      std::string out;
      for (std::uint32_t o : ops) {
        std::string n(agent.operator_name(o));
        out += (out.empty() ? "" : json ? "," : " ") + (json ? json_quote(n) : n);
      }
      return out;
    };
    if (jsonl) {
      std::string outs;
      for (std::uint32_t o = 0; o < d.outputs.size(); ++o)
        outs += fmt::format("{}{}:{}", o ? "," : "", json_quote(std::string(agent.output_name(o))),
                            json_val(agent, d.outputs[o]));
      std::string binds;
      for (const rt::Binding& bd : d.bindings)
        binds += fmt::format("{}{}:{}", binds.empty() ? "" : ",", json_quote(std::string(bd.name)),
                             bd.value.kind == rt::VKind::Object ? "\"#" + std::to_string(bd.value.integer) + "\""
                                                                : json_val(agent, bd.value));
      std::string fired;
      for (std::uint32_t r : d.fired)
        fired += (fired.empty() ? "" : ",") + json_quote(agent.network().sym(agent.network().productions[r].name));
      fmt::print("{{\"cycle\":{},\"time\":{},\"outcome\":\"{}\",\"selected\":{},\"by_policy\":{},"
                 "\"candidates\":[{}],\"impasse\":[{}],\"bindings\":{{{}}},\"outputs\":{{{}}},\"fired\":[{}]{}{}{}}}\n",
                 d.cycle, time < 0 ? "null" : fmt::format("{}", time), rt::outcome_text(d.outcome),
                 d.selected == rt::kNoId ? "null" : json_quote(std::string(agent.operator_name(d.selected))),
                 d.by_policy, names(d.candidates, true), names(d.involved, true), binds, outs, fired,
                 ok ? "" : ",\"frame_error\":" + json_quote(error),
                 d.error.empty() ? "" : ",\"error\":" + json_quote(d.error),
                 args.timing ? fmt::format(",\"nanos\":{}", d.nanos) : "");
    } else {
      std::string what;
      if (d.outcome == rt::OutcomeKind::Selected || d.outcome == rt::OutcomeKind::Indifferent)
        what = std::string(agent.operator_name(d.selected));
      else
        what = fmt::format("impasse {}{}", rt::outcome_text(d.outcome),
                           d.involved.empty() ? "" : " { " + names(d.involved, false) + " }");
      if (d.impasse())
        what += d.selected != rt::kNoId ? fmt::format(" -> {} (policy)", agent.operator_name(d.selected))
                : !d.by_policy          ? " (outputs kept)"
                : d.outcome == rt::OutcomeKind::None && !agent.network().policies.none_keep_previous
                    ? " -> on-none behavior"
                    : " (outputs kept: keep-previous)";
      std::string when = time < 0 ? "" : fmt::format(" t={}s", time);
      fmt::print("cycle {}{}: {:<28} {}\n", d.cycle, when, what, outputs_text(agent, d));
    }
    if (args.trace) {
      std::string wm = agent.working_memory();
      std::string chain = agent.preference_chain();
      if (jsonl) {
        fmt::print(stderr, "--- cycle {} working memory\n{}--- decision\n{}", d.cycle, wm, chain);
      } else {
        fmt::print("  working memory:\n");
        for (std::size_t at = 0; at < wm.size();) {
          std::size_t nl = wm.find('\n', at);
          fmt::print("    {}\n", wm.substr(at, nl - at));
          at = nl + 1;
        }
        fmt::print("{}", chain);
      }
    }
    for (const std::string& e : args.explain) fmt::print(jsonl ? stderr : stdout, "{}", agent.why(e));
  }
  if (frame_errors || runtime_errors)
    fmt::print(stderr, "norm: {} frame error{}, {} runtime error{}\n", frame_errors, frame_errors == 1 ? "" : "s",
               runtime_errors, runtime_errors == 1 ? "" : "s");
  return frame_errors || runtime_errors ? 1 : 0;
}

}  // namespace norm::cli
