#include "experiment/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace norm::exp {
namespace {

const MetricInfo* info(const std::string& name) {
  for (const MetricInfo& m : metric_infos())
    if (name == m.name) return &m;
  return nullptr;
}

// A JSON string. Control characters are escaped: a record is one line,
// and a scenario's name (input data) may hold a newline.
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned>(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string number(double v, int digits) {
  if (!std::isfinite(v)) return "null";
  std::string s = fmt::format("{:.{}f}", v, digits);
  return s == fmt::format("-{:.{}f}", 0.0, digits) ? s.substr(1) : s;
}

// A terminal table's column label: short, with the unit on a line of its
// own beneath (docs/metrics.md has the full names).
std::string short_label(const MetricInfo& m) {
  static const std::vector<std::pair<std::string, std::string>> labels = {
      {"distance", "distance"}, {"duration", "duration"}, {"violation", "violation"},
      {"violation_peak", "viol. peak"}, {"violation_share", "viol. time"}, {"accel_energy", "accel. energy"},
      {"min_distance", "min. distance"}, {"path_length", "path"}, {"intimate", "intimate"}, {"personal", "personal"},
      {"social", "social"}, {"mean_speed", "speed"}, {"peak_jerk", "peak jerk"}, {"not_moving", "stopped"},
      {"tie_share", "ties"}, {"conflict_share", "conflicts"}, {"none_share", "no-change"},
      {"constraint_share", "constraint"}, {"window_jerk", "switch jerk"}, {"window_jerk_energy", "switch jerk E"},
      {"accel_mean_square", "mean accel.²"}, {"jerk_mean_square", "mean jerk²"}, {"speed_change", "Δv a cycle"},
      {"contacts_robot_moving", "contacts (robot)"}, {"contacts_people_moving", "contacts (people)"},
      {"norm_share", "norm applies"}, {"ess", "ESS"}};
  for (const auto& [name, label] : labels)
    if (name == m.name) return label;
  return m.header;
}

}  // namespace

const std::vector<std::string>& table3_columns() {
  static const std::vector<std::string> c = {"distance",       "duration",        "violation",
                                             "violation_peak", "violation_share", "accel_energy",
                                             "jerk_energy"};
  return c;
}

const std::vector<std::string>& social_columns() {
  static const std::vector<std::string> c = {
      "min_distance", "intimate",   "personal",   "social",    "collisions",
      "path_length",  "not_moving", "mean_speed", "peak_jerk", "success"};
  return c;
}

const std::vector<std::string>& decision_columns() {
  static const std::vector<std::string> c = {
      "tie_share",   "conflict_share",     "none_share",        "constraint_share", "switches",
      "window_jerk", "window_jerk_energy", "accel_mean_square", "jerk_mean_square", "speed_change"};
  return c;
}

bool parse_table_format(const std::string& s, TableFormat& out) {
  if (s == "text")
    out = TableFormat::Text;
  else if (s == "markdown")
    out = TableFormat::Markdown;
  else if (s == "csv")
    out = TableFormat::Csv;
  else if (s == "json")
    out = TableFormat::Json;
  else
    return false;
  return true;
}

std::vector<TableRow> aggregate(const std::vector<RunRecord>& runs) {
  std::vector<TableRow> rows;
  std::vector<std::vector<const RunRecord*>> members;
  for (const RunRecord& r : runs) {
    std::size_t k = 0;
    while (k < rows.size() && !(rows[k].scenario == r.scenario && rows[k].system == r.system)) ++k;
    if (k == rows.size()) {
      rows.push_back({r.scenario, r.system, 0, {}, {}});
      members.emplace_back();
    }
    members[k].push_back(&r);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    TableRow& row = rows[k];
    row.runs = members[k].size();
    double n = static_cast<double>(row.runs);
    for (const MetricInfo& m : metric_infos()) {
      double sum = 0;
      for (const RunRecord* r : members[k]) sum += r->metrics.*m.field;
      double mean = sum / n, ss = 0;
      for (const RunRecord* r : members[k])
        ss += (r->metrics.*m.field - mean) * (r->metrics.*m.field - mean);
      row.mean.*m.field = mean;
      row.std.*m.field = row.runs > 1 ? std::sqrt(ss / (n - 1)) : 0;
    }
  }
  // Scenarios in their first order, systems within a scenario likewise: a
  // stable sort keeps that, grouping the rows of one scenario together.
  std::vector<std::string> order;
  for (const TableRow& r : rows)
    if (std::find(order.begin(), order.end(), r.scenario) == order.end())
      order.push_back(r.scenario);
  std::stable_sort(rows.begin(), rows.end(), [&](const TableRow& a, const TableRow& b) {
    return std::find(order.begin(), order.end(), a.scenario) <
           std::find(order.begin(), order.end(), b.scenario);
  });
  return rows;
}

std::string render_table(const std::vector<TableRow>& rows, const std::vector<std::string>& columns,
                         TableFormat format, bool with_std, const std::string& title) {
  std::vector<const MetricInfo*> cols;
  for (const std::string& c : columns)
    if (const MetricInfo* m = info(c)) cols.push_back(m);
  if (format == TableFormat::Json) {
    std::string out = "[";
    for (std::size_t r = 0; r < rows.size(); ++r) {
      out += fmt::format("{}{{\"scenario\":{},\"system\":{},\"runs\":{}", r ? ",\n " : "",
                         quote(rows[r].scenario), quote(rows[r].system), rows[r].runs);
      for (const MetricInfo* m : cols) {
        out += fmt::format(",\"{}\":{}", m->name, number(rows[r].mean.*m->field, 6));
        if (with_std)
          out += fmt::format(",\"{}_std\":{}", m->name, number(rows[r].std.*m->field, 6));
      }
      out += "}";
    }
    return out + "]\n";
  }
  // Header cells and body cells as text, then laid out. CSV has the
  // metrics' snake_case names (units: docs/metrics.md); a terminal table
  // short labels over a row of units; Markdown "name (unit)".
  std::vector<std::string> header = {"scenario", "system", "runs"}, units = {"", "", ""};
  for (const MetricInfo* m : cols) {
    if (format == TableFormat::Csv) header.push_back(m->name);
    else if (format == TableFormat::Text) header.push_back(short_label(*m)), units.push_back(m->unit);
    else header.push_back(*m->unit ? fmt::format("{} ({})", m->header, m->unit) : std::string(m->header));
  }
  std::vector<std::vector<std::string>> body;
  for (const TableRow& row : rows) {
    std::vector<std::string> cells = {row.scenario, row.system, std::to_string(row.runs)};
    for (const MetricInfo* m : cols) {
      std::string c = number(row.mean.*m->field, m->digits);
      if (with_std && format != TableFormat::Csv) c += " ± " + number(row.std.*m->field, m->digits);
      cells.push_back(c);
    }
    if (with_std && format == TableFormat::Csv)
      for (const MetricInfo* m : cols) cells.push_back(number(row.std.*m->field, m->digits));
    body.push_back(std::move(cells));
  }
  if (with_std && format == TableFormat::Csv)
    for (const MetricInfo* m : cols) header.push_back(std::string(m->name) + "_std");
  std::string out;
  if (format == TableFormat::Csv) {
    auto line = [](const std::vector<std::string>& cells) {
      std::string l;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        bool q = cells[i].find_first_of(",\"") != std::string::npos;
        l += (i ? "," : "") + (q ? quote(cells[i]) : cells[i]);
      }
      return l + "\n";
    };
    out += line(header);
    for (const auto& b : body) out += line(b);
    return out;
  }
  // Widths in characters (± is one character, two bytes).
  auto width = [](const std::string& s) {
    std::size_t w = 0;
    for (char c : s) w += (static_cast<unsigned char>(c) & 0xc0) != 0x80;
    return w;
  };
  std::vector<std::size_t> w(header.size(), 0);
  for (std::size_t i = 0; i < header.size(); ++i) w[i] = width(header[i]);
  if (format == TableFormat::Text)
    for (std::size_t i = 0; i < units.size(); ++i) w[i] = std::max(w[i], width(units[i]));
  for (const auto& b : body)
    for (std::size_t i = 0; i < b.size(); ++i) w[i] = std::max(w[i], width(b[i]));
  auto pad = [&](const std::string& s, std::size_t i, bool right) {
    std::string sp(w[i] - width(s), ' ');
    return right ? sp + s : s + sp;
  };
  if (!title.empty())
    out += format == TableFormat::Markdown ? "### " + title + "\n\n" : title + "\n";
  if (format == TableFormat::Markdown) {
    std::string h = "|", sep = "|";
    for (std::size_t i = 0; i < header.size(); ++i) {
      h += " " + pad(header[i], i, false) + " |";
      sep += std::string(w[i] + 1, '-') + (i >= 2 ? ":|" : " |");
    }
    out += h + "\n" + sep + "\n";
    for (const auto& b : body) {
      std::string l = "|";
      for (std::size_t i = 0; i < b.size(); ++i) l += " " + pad(b[i], i, i >= 2) + " |";
      out += l + "\n";
    }
    return out;
  }
  std::string h, u;
  for (std::size_t i = 0; i < header.size(); ++i) h += (i ? "  " : "") + pad(header[i], i, i >= 2);
  for (std::size_t i = 0; i < units.size(); ++i) u += (i ? "  " : "") + pad(units[i], i, i >= 2);
  out += h + "\n";
  while (!u.empty() && u.back() == ' ') u.pop_back();
  if (!u.empty()) out += u + "\n";
  std::size_t total = 0;
  for (std::size_t x : w) total += x + 2;
  out += std::string(total - 2, '-') + "\n";
  std::string last;
  for (const auto& b : body) {
    std::string l;
    for (std::size_t i = 0; i < b.size(); ++i)
      l += (i ? "  " : "") + pad(i == 0 && b[0] == last ? "" : b[i], i, i >= 2);
    last = b[0];
    out += l + "\n";
  }
  return out;
}

std::string render_summary(const std::vector<TableRow>& rows, TableFormat format) {
  std::string out;
  std::vector<std::string> scenarios;
  for (const TableRow& r : rows)
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end())
      scenarios.push_back(r.scenario);
  auto find = [&](const std::string& sc, const char* sys) -> const TableRow* {
    for (const TableRow& r : rows)
      if (r.scenario == sc && r.system == sys) return &r;
    return nullptr;
  };
  // Where v lies against the baselines, lower being better.
  auto place = [](double v, double a, double b) {
    double lo = std::min(a, b), hi = std::max(a, b);
    return v < lo ? "better than both" : v <= hi ? "between them" : "worse than both";
  };
  for (const std::string& sc : scenarios) {
    const TableRow *n = find(sc, "norms"), *s = find(sc, "norms-smooth"),
                   *slow = find(sc, "baseline-slow"), *fast = find(sc, "baseline-fast");
    if (!n || !s) continue;
    if (n->mean.switches == 0 && s->mean.switches == 0) {
      out += fmt::format("{}{}: no limit switches in either system: the norms keep one speed limit, so there is "
                         "no reconfiguration to compare\n",
                         format == TableFormat::Markdown ? "- " : "", sc);
      continue;
    }
    double ratio = n->mean.window_jerk / std::max(s->mean.window_jerk, 1e-12);
    double points = s->mean.violation_share - n->mean.violation_share;
    bool jerk_ok = ratio >= 2, violation_ok = points <= 1;
    std::string line = fmt::format(
        "{}: norms-smooth against norms (the same smoother; only how a limit change is executed differs): "
        "jerk around limit switches {:.2f} against {:.2f} (m/s³)² ({:.1f}x lower; target ≥ 2x), "
        "{:.1f} and {:.1f} switches a minute, violation {:.1f} % against {:.1f} % ({:+.1f} points; target ≤ +1): {}",
        sc, s->mean.window_jerk, n->mean.window_jerk, ratio, s->mean.switches, n->mean.switches,
        s->mean.violation_share, n->mean.violation_share, points,
        jerk_ok && violation_ok ? "meets both targets"
        : jerk_ok               ? "does NOT meet the violation target"
        : violation_ok          ? "does NOT meet the jerk target"
                                : "meets NEITHER target");
    if (slow && fast)
      line += fmt::format(
          "; distance {:.2f} m ({}: {:.2f}-{:.2f}), duration {:.1f} s ({}: {:.1f}-{:.1f})",
          s->mean.distance, place(s->mean.distance, slow->mean.distance, fast->mean.distance),
          std::min(slow->mean.distance, fast->mean.distance),
          std::max(slow->mean.distance, fast->mean.distance), s->mean.duration,
          place(s->mean.duration, slow->mean.duration, fast->mean.duration),
          std::min(slow->mean.duration, fast->mean.duration),
          std::max(slow->mean.duration, fast->mean.duration));
    out += (format == TableFormat::Markdown ? "- " : "") + line + "\n";
  }
  if (out.empty()) return out;
  std::string title = "Smooth reconfiguration (norms-smooth), against norms and the baselines";
  return (format == TableFormat::Markdown ? "### " + title + "\n\n" : title + "\n") + out;
}

std::string run_json(const RunRecord& r) {
  std::string out = fmt::format(
      "{{\"scenario\":{},\"system\":{},\"seed\":{},\"norms\":{},\"calibration\":{},\"nav_perception\":{},\"simulated\":{},\"wall\":{}",
      quote(r.scenario), quote(r.system), r.seed, quote(r.norms), quote(r.calibration), quote(r.nav_perception),
      number(r.simulated, 3),
      number(r.wall, 4));
  out += ",\"metrics\":{";
  bool first = true;
  for (const MetricInfo& m : metric_infos()) {
    out += fmt::format("{}\"{}\":{}", first ? "" : ",", m.name, number(r.metrics.*m.field, 9));
    first = false;
  }
  out += "}";
  if (const Provenance& p = r.from; p.known())
    out += fmt::format(
        ",\"sweep\":{{\"run\":{},\"runs\":{},\"shard\":{},\"shards\":{},\"digest\":{}}},"
        "\"digests\":{{\"build\":{},\"norms\":{},\"scenario\":{}}}",
        p.run, p.runs, p.shard, p.shards, quote(p.sweep), quote(p.build), quote(p.norms), quote(p.scenario));
  return out + "}";
}

}  // namespace norm::exp
