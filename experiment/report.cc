#include "experiment/report.h"

#include <cstring>
#include <cerrno>
#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "experiment/report_assets.h"

namespace norm::exp {
namespace {

std::string esc(const std::string& s) {  // HTML text
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

std::string jstr(const std::string& s) {  // a JSON string, safe inside <script>
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      o += '\\', o += c;
    else if (c == '<')
      o += "\\u003c";
    else if (static_cast<unsigned char>(c) < 0x20)
      o += fmt::format("\\u{:04x}", static_cast<int>(c));
    else
      o += c;
  }
  return o + "\"";
}

// Numbers with a fixed number of decimals, trailing zeros dropped.
void num(std::string& out, double v, int digits) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  std::string s = fmt::format("{:.{}f}", v, digits);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  out += s;
}

template <class F>
void series(std::string& out, const char* name, const std::vector<Sample>& s, int digits, F f) {
  out += fmt::format(",\"{}\":[", name);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i) out += ',';
    num(out, f(s[i], i), digits);
  }
  out += ']';
}

std::string run_data(const RunResult& r) {
  const std::vector<Sample>& s = r.trace.samples;
  std::string o = fmt::format("{{\"scenario\":{},\"system\":{},\"seed\":{},\"settled\":{}",
                              jstr(r.scenario), jstr(r.system), r.seed, r.settled);
  o += ",\"operators\":[";
  for (std::size_t i = 0; i < r.trace.operators.size(); ++i)
    o += (i ? "," : "") + jstr(r.trace.operators[i]);
  o += "],\"outcomes\":[";
  for (std::size_t i = 0; i < r.trace.outcomes.size(); ++i)
    o += (i ? "," : "") + jstr(r.trace.outcomes[i]);
  o += "],\"metrics\":{";
  bool first = true;
  for (const MetricInfo& m : metric_infos()) {
    o += fmt::format("{}\"{}\":", first ? "" : ",", m.name);
    num(o, r.metrics.*m.field, 4);
    first = false;
  }
  o += "}";
  // acceleration and jerk as the metrics define them (docs/metrics.md)
  std::vector<double> acc(s.size(), 0), jerk(s.size(), 0);
  for (std::size_t i = 1; i < s.size(); ++i) acc[i] = (s[i].v - s[i - 1].v) / (s[i].t - s[i - 1].t);
  for (std::size_t i = 2; i < s.size(); ++i)
    jerk[i] = (acc[i] - acc[i - 1]) / (s[i].t - s[i - 1].t);
  series(o, "t", s, 2, [](const Sample& q, std::size_t) { return q.t; });
  series(o, "v", s, 3, [](const Sample& q, std::size_t) { return q.v; });
  series(o, "limit", s, 3, [](const Sample& q, std::size_t) { return q.limit; });
  series(o, "admissible", s, 3, [](const Sample& q, std::size_t) { return q.admissible; });
  series(o, "norm", s, 3, [](const Sample& q, std::size_t) { return q.norm_limit; });
  series(o, "dist", s, 2, [](const Sample& q, std::size_t) { return q.target_distance; });
  series(o, "acc", s, 3, [&](const Sample&, std::size_t i) { return acc[i]; });
  series(o, "jerk", s, 2, [&](const Sample&, std::size_t i) { return jerk[i]; });
  series(o, "op", s, 0, [](const Sample& q, std::size_t) { return static_cast<double>(q.op); });
  series(o, "oc", s, 0, [](const Sample& q, std::size_t) { return static_cast<double>(q.outcome); });
  // an impasse's operators, as a bit mask (exact in a double up to 53 operators)
  series(o, "inv", s, 0, [](const Sample& q, std::size_t) { return static_cast<double>(q.involved & ((std::uint64_t{1} << 53) - 1)); });
  series(o, "x", s, 2, [](const Sample& q, std::size_t) { return q.x; });
  series(o, "y", s, 2, [](const Sample& q, std::size_t) { return q.y; });
  series(o, "h", s, 2, [](const Sample& q, std::size_t) { return q.heading; });
  series(o, "gx", s, 2, [](const Sample& q, std::size_t) { return q.goal_x; });
  series(o, "gy", s, 2, [](const Sample& q, std::size_t) { return q.goal_y; });
  o += fmt::format(",\"followed\":{},\"snaps\":[", r.trace.followed);
  for (std::size_t k = 0; k < r.trace.snapshots.size(); ++k) {
    const Snapshot& sn = r.trace.snapshots[k];
    o += k ? ",{\"t\":" : "{\"t\":";
    num(o, sn.t, 2);
    o += ",\"p\":[";
    for (std::size_t i = 0; i < sn.people.size(); ++i) {
      if (i) o += ',';
      num(o, sn.people[i].x, 2);
      o += ',';
      num(o, sn.people[i].y, 2);
    }
    o += "],\"path\":[";
    for (std::size_t i = 0; i < sn.path.size(); ++i) {
      if (i) o += ',';
      num(o, sn.path[i].x, 2);
      o += ',';
      num(o, sn.path[i].y, 2);
    }
    o += "]}";
  }
  return o + "]}";
}

std::string scenario_data(const std::string& name, const sim::Scenario& sc) {
  std::string o = fmt::format("{}:{{\"walls\":[", jstr(name));
  for (std::size_t i = 0; i < sc.world.walls.size(); ++i) {
    const sim::Segment& w = sc.world.walls[i];
    o += i ? "," : "";
    for (double v : {w.a.x, w.a.y, w.b.x, w.b.y}) num(o, v, 2), o += ',';
    o.pop_back();
  }
  o += "],\"regions\":[";
  for (std::size_t i = 0; i < sc.world.regions.size(); ++i) {
    const sim::Region& r = sc.world.regions[i];
    o += fmt::format("{}{{\"topology\":{},\"polygon\":[", i ? "," : "",
                     jstr(sim::topology_name(r.topology)));
    for (std::size_t k = 0; k < r.polygon.size(); ++k) {
      if (k) o += ',';
      num(o, r.polygon[k].x, 2);
      o += ',';
      num(o, r.polygon[k].y, 2);
    }
    o += "]}";
  }
  return o + "]}";
}

std::string html_table(const std::vector<TableRow>& rows, const std::vector<std::string>& columns) {
  std::string o = "<table><thead><tr><th>scenario</th><th>system</th><th>runs</th>";
  std::vector<const MetricInfo*> cols;
  for (const std::string& c : columns)
    for (const MetricInfo& m : metric_infos())
      if (c == m.name) cols.push_back(&m);
  for (const MetricInfo* m : cols)
    o += fmt::format("<th>{}{}</th>", esc(m->header), *m->unit ? " (" + esc(m->unit) + ")" : "");
  o += "</tr></thead><tbody>";
  for (const TableRow& r : rows) {
    o += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td>", esc(r.scenario), esc(r.system),
                     r.runs);
    for (const MetricInfo* m : cols)
      o += fmt::format("<td>{:.{}f} <small>± {:.{}f}</small></td>", r.mean.*m->field, m->digits,
                       r.std.*m->field, m->digits);
    o += "</tr>";
  }
  return o + "</tbody></table>";
}

}  // namespace

bool report_available() {
  return report_assets::uplot_js[0] != '\0';
}

std::string write_report(const std::string& path, const std::vector<RunResult>& runs,
                         const std::vector<RunRecord>& records,
                         const std::vector<const sim::Scenario*>& scenarios,
                         const std::vector<std::string>& scenario_names,
                         const std::string& command_line) {
  if (!report_available())
    return "this build has no report: the plotting library (uPlot) was not installed when it was "
           "built "
           "(tools/install-deps.sh installs it with npm)";
  errno = 0;
  std::ofstream out(path, std::ios::binary);
  if (!out) return "cannot write `" + path + "`: " + (errno ? std::strerror(errno) : "the open failed");
  std::vector<TableRow> rows = aggregate(records);
  out << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>norm "
         "experiment</title>\n";
  out << "<!-- uPlot (MIT license), bundled:\n" << report_assets::uplot_license << "\n-->\n";
  out << "<style>" << report_assets::uplot_css << "</style>\n<style>" << report_assets::page_css
      << "</style>\n";
  out << "</head><body>\n<h1>norm experiment</h1>\n<p class=\"cmd\"><code>" << esc(command_line)
      << "</code></p>\n";
  out << "<h2>Table III, mean ± standard deviation over seeds</h2>\n"
      << html_table(rows, table3_columns()) << "\n";
  out << "<h2>Social navigation metrics</h2>\n" << html_table(rows, social_columns()) << "\n";
  out << "<h2>Decisions and reconfiguration</h2>\n" << html_table(rows, decision_columns()) << "\n";
  out << "<h2>Runs</h2>\n<div id=\"runs\"></div>\n<pre id=\"selftest\"></pre>\n";
  out << "<script id=\"data\" type=\"application/json\">{\"scenarios\":{";
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    out << (i ? "," : "") << scenario_data(scenario_names[i], *scenarios[i]);
  out << "},\"runs\":[";
  for (std::size_t i = 0; i < runs.size(); ++i) out << (i ? ",\n" : "") << run_data(runs[i]);
  out << "]}</script>\n";
  out << "<script>" << report_assets::uplot_js << "</script>\n<script>" << report_assets::page_js
      << "</script>\n";
  out << "</body></html>\n";
  errno = 0;
  out.close();
  if (!out) return "cannot write `" + path + "`: " + (errno ? std::strerror(errno) : "the write failed");
  return "";
}

}  // namespace norm::exp
