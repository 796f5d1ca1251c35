#include "experiment/thesis.h"

#include "compiler/diag/input_file.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace norm::exp {
namespace {

// The columns both tables have, in the thesis's order.
struct Column {
  const char* header;
  double Metrics::*ours;
  double ThesisRow::*theirs;
  int digits;
};
const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"distance (m)", &Metrics::distance, &ThesisRow::distance, 2},
      {"duration (s)", &Metrics::duration, &ThesisRow::duration, 1},
      {"speed violation (m/s)", &Metrics::violation, &ThesisRow::violation, 3},
      {"duration violation (%)", &Metrics::violation_share, &ThesisRow::violation_share, 1},
      {"acceleration energy ((m/s²)² s)", &Metrics::accel_energy, &ThesisRow::accel_energy, 3},
      {"jerk energy ((m/s³)² s)", &Metrics::jerk_energy, &ThesisRow::jerk_energy, 3},
  };
  return c;
}

// An ordering the thesis reports in its section IV (Results), for every scenario.
struct Ordering {
  const char* claim;
  std::size_t column;  // in columns()
  const char *a, *b;   // a > b
};
const std::vector<Ordering>& orderings() {
  static const std::vector<Ordering> o = {
      {"baseline-slow keeps farther from the person than baseline-fast", 0, "baseline-slow", "baseline-fast"},
      {"baseline-slow keeps farther from the person than the norms", 0, "baseline-slow", "norms"},
      {"baseline-slow takes longer than baseline-fast", 1, "baseline-slow", "baseline-fast"},
      {"baseline-slow takes longer than the norms", 1, "baseline-slow", "norms"},
      {"baseline-fast violates the norms' speed longer than the norms do", 3, "baseline-fast", "norms"},
      {"baseline-fast spends more acceleration energy than baseline-slow", 4, "baseline-fast", "baseline-slow"},
      {"the norms spend more acceleration energy than baseline-slow", 4, "norms", "baseline-slow"},
      {"baseline-fast spends more jerk energy than baseline-slow", 5, "baseline-fast", "baseline-slow"},
      {"the norms spend more jerk energy than baseline-slow", 5, "norms", "baseline-slow"},
  };
  return o;
}

std::string trim(std::string s) {
  std::size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

struct Stats {
  double mean = 0, std = 0;
  std::size_t n = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  for (double x : v) s.mean += x / static_cast<double>(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(s.std / static_cast<double>(v.size() - 1)) : 0;
  return s;
}

using BySeed = std::map<std::uint64_t, const Metrics*>;

std::string ordering_line(const Ordering& o, const std::map<std::string, BySeed>& ours,
                          const std::map<std::string, const ThesisRow*>& theirs) {
  const Column& c = columns()[o.column];
  auto ta = theirs.find(o.a), tb = theirs.find(o.b);
  auto oa = ours.find(o.a), ob = ours.find(o.b);
  if (ta == theirs.end() || tb == theirs.end() || oa == ours.end() || ob == ours.end()) return {};
  double x = ta->second->*c.theirs, y = tb->second->*c.theirs;
  std::string thesis = fmt::format("{} ({:.{}f} against {:.{}f})", x > y ? "holds" : "does not hold", x, c.digits, y,
                                   c.digits);
  std::vector<double> va, vb;
  std::size_t seeds = 0, held = 0;
  for (const auto& [seed, m] : oa->second) {
    va.push_back(m->*c.ours);
    auto it = ob->second.find(seed);
    if (it == ob->second.end()) continue;
    ++seeds;
    held += m->*c.ours > it->second->*c.ours;
  }
  for (const auto& [seed, m] : ob->second) vb.push_back(m->*c.ours);
  Stats sa = stats(va), sb = stats(vb);
  std::string us = fmt::format("{} ({:.{}f} ± {:.{}f} against {:.{}f} ± {:.{}f}; in {} of {} seeds)",
                               sa.mean > sb.mean ? "holds" : "does not hold", sa.mean, c.digits, sa.std, c.digits,
                               sb.mean, c.digits, sb.std, c.digits, held, seeds);
  return fmt::format("| {} | {} | {} |\n", o.claim, thesis, us);
}

}  // namespace

std::string read_thesis_table(const std::string& path, std::vector<ThesisRow>& out) {
  std::string text;
  if (std::string why = read_input_file(path, std::size_t{1} << 20, text); !why.empty())
    return fmt::format("{}: error: cannot read the thesis's table: {}", path, why);
  std::istringstream in(text);
  std::string line;
  bool header = false;
  for (int n = 1; std::getline(in, line); ++n) {
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "scenario,system,distance,duration,violation,violation_share,accel_energy,jerk_energy")
        return fmt::format("{}:{}: error: expected the header scenario,system,distance,duration,violation,"
                           "violation_share,accel_energy,jerk_energy",
                           path, n);
      header = true;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(trim(cell));
    ThesisRow r;
    try {
      if (f.size() != 8) throw std::invalid_argument("cells");
      std::size_t used = 0;
      r.scenario = std::stoi(f[0], &used);
      if (used != f[0].size() || r.scenario < 0) throw std::invalid_argument("scenario");
      r.system = f[1];
      double* v[] = {&r.distance, &r.duration, &r.violation, &r.violation_share, &r.accel_energy, &r.jerk_energy};
      for (int k = 0; k < 6; ++k) {
        *v[k] = std::stod(f[static_cast<std::size_t>(k) + 2], &used);
        if (used != f[static_cast<std::size_t>(k) + 2].size() || !std::isfinite(*v[k]))
          throw std::invalid_argument("number");
      }
    } catch (const std::exception&) {
      return fmt::format("{}:{}: error: expected a scenario number, a system and six numbers", path, n);
    }
    out.push_back(r);
  }
  if (out.empty()) return fmt::format("{}: error: the thesis's table has no rows", path);
  return {};
}

std::string render_thesis_comparison(const std::vector<RunRecord>& records, const std::vector<ThesisRow>& thesis,
                                     TableFormat format) {
  std::map<int, std::map<std::string, BySeed>> ours;
  std::vector<int> order;
  for (const RunRecord& r : records) {
    int k = -1;
    if (std::sscanf(r.scenario.c_str(), "office-%d", &k) != 1 || r.scenario != fmt::format("office-{}", k)) continue;
    if (!ours.count(k)) order.push_back(k);
    ours[k][r.system][r.seed] = &r.metrics;
  }
  bool md = format == TableFormat::Markdown;
  std::string out;
  for (int k : order) {
    std::map<std::string, const ThesisRow*> theirs;
    for (const ThesisRow& t : thesis)
      if (t.scenario == k) theirs[t.system] = &t;
    if (theirs.empty()) continue;
    out += fmt::format("{}office-{} beside the thesis's scenario {}\n\n", md ? "#### " : "", k, k);
    out += "| system | source |";
    for (const Column& c : columns()) out += fmt::format(" {} |", c.header);
    out += "\n|---|---|";
    for (std::size_t i = 0; i < columns().size(); ++i) out += "---:|";
    out += "\n";
    for (const char* sys : {"baseline-slow", "baseline-fast", "norms"}) {
      if (auto t = theirs.find(sys); t != theirs.end()) {
        out += fmt::format("| {} | thesis |", sys);
        for (const Column& c : columns()) out += fmt::format(" {:.{}f} |", t->second->*c.theirs, c.digits);
        out += "\n";
      }
      if (auto o = ours[k].find(sys); o != ours[k].end()) {
        out += fmt::format("| {} | ours, {} seeds |", sys, o->second.size());
        for (const Column& c : columns()) {
          std::vector<double> v;
          for (const auto& [seed, m] : o->second) v.push_back(m->*c.ours);
          Stats s = stats(v);
          out += fmt::format(" {:.{}f} ± {:.{}f} |", s.mean, c.digits, s.std, c.digits);
        }
        out += "\n";
      }
    }
    out += "\n| ordering the thesis reports | in the thesis's table | in our runs |\n|---|---|---|\n";
    for (const Ordering& o : orderings()) out += ordering_line(o, ours[k], theirs);
    out += "\n";
  }
  return out;
}

}  // namespace norm::exp
