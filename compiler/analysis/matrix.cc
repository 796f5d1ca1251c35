#include "compiler/analysis/matrix.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace norm {

Matrix build_matrix(const Program& p, const Analysis& a) {
  Matrix m;
  PreferenceTable table(p);
  const WitnessText text(p);
  std::size_t n = a.operators.size();
  for (Index op : a.operators) m.names.push_back(p.productions[op].name);
  m.cell.assign(n, std::vector<std::string>(n));
  m.why.assign(n, std::vector<std::string>(n));
  // A witness for each pair proposed together: the first region with both.
  // (the region with the fewest other candidates, so the pair stands out).
  auto witness = [&](Index x, Index y) -> std::string {
    const Region* best = nullptr;
    for (const Region& r : a.regions)
      if (std::count(r.candidates.begin(), r.candidates.end(), x) &&
          std::count(r.candidates.begin(), r.candidates.end(), y) &&
          (!best || r.candidates.size() < best->candidates.size()))
        best = &r;
    return best ? text(best->witness) : std::string{};
  };
  // Whether some region proposes x and y with two of `>`, `<`, `=` between
  // them active at once.
  auto contradict = [&](Index x, Index y) {
    for (const Region& r : a.regions) {
      if (!std::count(r.candidates.begin(), r.candidates.end(), x) ||
          !std::count(r.candidates.begin(), r.candidates.end(), y))
        continue;
      bool gt = false, lt = false, eq = false;
      for (const auto& e : table.entries()) {
        if (e.source != kNone && e.source < r.active.size() && !r.active[e.source]) continue;
        gt |= e.kind == Preference::Kind::Better && e.left == x && e.right == y;
        lt |= e.kind == Preference::Kind::Better && e.left == y && e.right == x;
        eq |= e.kind == Preference::Kind::Indifferent &&
              ((e.left == x && e.right == y) || (e.left == y && e.right == x));
      }
      if (gt + lt + eq > 1) return true;
    }
    return false;
  };
  // A pair no binary preference relates may still be decided by unary ones
  // (best, worst, require, prohibit, reject): `>u` / `<u` when, wherever
  // both are proposed, the procedure on the two alone selects the same one.
  auto unary_cell = [&](Index x, Index y) -> std::string {
    Index winner = kNone;
    for (const Region& r : a.regions) {
      if (!std::count(r.candidates.begin(), r.candidates.end(), x) ||
          !std::count(r.candidates.begin(), r.candidates.end(), y))
        continue;
      Outcome o = decide(p, table, {x, y}, r.active);
      if (o.kind != Outcome::Kind::Selected || (winner != kNone && winner != o.winners[0])) return "?";
      winner = o.winners[0];
    }
    return winner == x ? ">u" : winner == y ? "<u" : "?";
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      Index x = a.operators[i], y = a.operators[j];
      if (i == j) {
        m.cell[i][j] = "-";
        continue;
      }
      bool gt = false, lt = false, eq = false, conditional = false;
      for (const auto& e : table.entries()) {
        bool cond = e.source != kNone && p.preferences[e.source].when != kNone;
        if (e.kind == Preference::Kind::Better && e.left == x && e.right == y) gt = true, conditional |= cond;
        if (e.kind == Preference::Kind::Better && e.left == y && e.right == x) lt = true, conditional |= cond;
        if (e.kind == Preference::Kind::Indifferent &&
            ((e.left == x && e.right == y) || (e.left == y && e.right == x)))
          eq = true, conditional |= cond;
      }
      // `!` only where contradicting preferences apply together (the
      // findings report exactly those as conflicts); declared ones that
      // never apply together are conditional.
      std::string rel = contradict(x, y) ? "!" : (gt + lt + eq > 1) ? "*" : gt ? ">" : lt ? "<" : eq ? "=" : "?";
      if (rel == "?") rel = unary_cell(x, y);
      if (!a.co[i][j]) {
        m.cell[i][j] = "X";
        m.why[i][j] = rel == "?" ? "never proposed together"
                                 : fmt::format("never proposed together (a `{}` preference is declared)", rel);
        continue;
      }
      // `*`: what the cell says holds only while conditions hold (a `!`
      // from conditional preferences too: elsewhere the pair may tie).
      if (conditional && (rel == ">" || rel == "<" || rel == "=" || rel == "!")) rel += "*";
      m.cell[i][j] = rel;
      m.why[i][j] = "proposed together in: " + witness(x, y);
    }
  return m;
}

std::string matrix_text(const Matrix& m) {
  std::size_t w = 0;
  for (const auto& s : m.names) w = std::max(w, s.size());
  std::string out = fmt::format("{:<{}}", "", w);
  for (std::size_t j = 0; j < m.names.size(); ++j) out += fmt::format(" {:>2}", j + 1);
  out += "\n";
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    out += fmt::format("{:<{}}", m.names[i], w);
    for (std::size_t j = 0; j < m.names.size(); ++j) out += fmt::format(" {:>2}", m.cell[i][j]);
    out += fmt::format("   {}\n", i + 1);
  }
  out += "\n> < =: row is better, worse, indifferent; *: conditional; X: never proposed together;\n"
         "u: decided by a unary preference (best, worst, require, prohibit, reject);\n"
         "?: proposed together, no preference; !: contradicting preferences; -: itself\n";
  return out;
}

namespace {
// A cell for Markdown: `<` and `>` as entities (`>u` too).
std::string md_cell(const std::string& c) {
  std::string o;
  for (char ch : c) o += ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : std::string(1, ch);
  return o;
}
}  // namespace

std::string matrix_markdown(const Matrix& m) {
  std::string out = "| |";
  for (const auto& s : m.names) out += " " + s + " |";
  out += "\n|---|";
  for (std::size_t j = 0; j < m.names.size(); ++j) out += "---|";
  out += "\n";
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    out += "| " + m.names[i] + " |";
    for (std::size_t j = 0; j < m.names.size(); ++j) {
      out += " " + md_cell(m.cell[i][j]) + " |";
    }
    out += "\n";
  }
  return out;
}

std::string matrix_csv(const Matrix& m) {
  std::string out = "operator";
  for (const auto& s : m.names) out += "," + s;
  out += "\n";
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    out += m.names[i];
    for (std::size_t j = 0; j < m.names.size(); ++j) out += "," + m.cell[i][j];
    out += "\n";
  }
  return out;
}

std::string matrix_json(const Matrix& m) {
  nlohmann::json j;
  j["operators"] = m.names;
  j["cells"] = nlohmann::json::array();
  for (std::size_t r = 0; r < m.names.size(); ++r)
    for (std::size_t c = 0; c < m.names.size(); ++c)
      if (r != c)
        j["cells"].push_back({{"row", m.names[r]}, {"column", m.names[c]}, {"cell", m.cell[r][c]},
                              {"why", m.why[r][c]}});
  return j.dump(2) + "\n";
}

std::string matrix_html(const Matrix& m, const std::string& title) {
  auto esc = [](const std::string& s) {
    std::string o;
    for (char c : s) {
      if (c == '<') o += "&lt;";
      else if (c == '>') o += "&gt;";
      else if (c == '&') o += "&amp;";
      else if (c == '"') o += "&quot;";
      else o += c;
    }
    return o;
  };
  std::string out = fmt::format(R"(<!doctype html>
<html><head><meta charset="utf-8"><title>{0}</title>
<style>
body {{ font-family: sans-serif; margin: 2em; }}
table {{ border-collapse: collapse; }}
th, td {{ border: 1px solid #bbb; padding: 4px 8px; text-align: center; }}
th.row {{ text-align: right; }}
td.X {{ background: #eee; color: #888; }}
td.q {{ background: #fdd; font-weight: bold; }}
td.bang {{ background: #f99; font-weight: bold; }}
td.rel {{ background: #dfd; }}
</style></head><body>
<h1>{0}</h1>
<p>Row against column: &gt; better, &lt; worse, = indifferent, * conditional,
X never proposed together (computed), ? proposed together without a preference,
! contradicting preferences. Hover a cell for its witness or reason.</p>
<table><tr><th></th>)",
                                esc(title));
  for (const auto& s : m.names) out += "<th>" + esc(s) + "</th>";
  out += "</tr>\n";
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    out += "<tr><th class=\"row\">" + esc(m.names[i]) + "</th>";
    for (std::size_t j = 0; j < m.names.size(); ++j) {
      const std::string& c = m.cell[i][j];
      std::string cls = c == "X" ? "X" : c == "?" ? "q" : c[0] == '!' ? "bang" : c == "-" ? "" : "rel";
      out += fmt::format("<td class=\"{}\" title=\"{}\">{}</td>", cls, esc(m.why[i][j]), esc(c));
    }
    out += "</tr>\n";
  }
  out += "</table></body></html>\n";
  return out;
}

namespace {

// One CSV record's fields (RFC 4180: a field in double quotes may hold
// commas, and "" stands for one quote); spaces around a field are dropped.
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  std::vector<bool> quoted(1, false);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') in_quotes = false;
      else out.back() += c;
    } else if (c == '"' && out.back().find_first_not_of(' ') == std::string::npos) {
      out.back().clear();
      in_quotes = true;
      quoted.back() = true;
    } else if (c == ',') {
      out.emplace_back();
      quoted.push_back(false);
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    std::string& f = out[k];
    if (quoted[k]) {  // what follows the closing quote (spaces) is dropped; the inside is kept as it is
      continue;
    }
    while (!f.empty() && f.front() == ' ') f.erase(f.begin());
    while (!f.empty() && f.back() == ' ') f.pop_back();
  }
  return out;
}

std::string mirror(std::string c) {
  if (!c.empty() && c[0] == '>') c[0] = '<';
  else if (!c.empty() && c[0] == '<') c[0] = '>';
  return c;
}

}  // namespace

std::string matrix_compare_markdown(const Matrix& m, const std::string& csv, std::string& error,
                                    std::size_t& differ) {
  std::vector<std::vector<std::string>> rows;
  std::string line;
  for (char c : csv + "\n") {
    if (c == '\n') {
      if (!line.empty()) rows.push_back(split_csv_line(line));
      line.clear();
    } else {
      line += c;
    }
  }
  if (rows.empty()) {
    error = "the CSV is empty";
    return {};
  }
  std::vector<std::string> cols(rows[0].begin() + 1, rows[0].end());
  std::size_t n = m.names.size();
  auto pos = [&](const std::string& name) -> std::size_t {
    auto it = std::find(m.names.begin(), m.names.end(), name);
    return it == m.names.end() ? n : static_cast<std::size_t>(it - m.names.begin());
  };
  std::vector<std::vector<std::string>> given(n, std::vector<std::string>(n));
  for (const std::string& c : cols)
    if (pos(c) == n) {
      error = fmt::format("the CSV names `{}`, which is not an operator of this program", c);
      return {};
    }
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::size_t i = pos(rows[r][0]);
    if (i == n) {
      error = fmt::format("line {} of the CSV names `{}`, which is not an operator", r + 1, rows[r][0]);
      return {};
    }
    for (std::size_t c = 0; c < cols.size() && c + 1 < rows[r].size(); ++c)
      if (!rows[r][c + 1].empty()) given[i][pos(cols[c])] = rows[r][c + 1];
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (given[i][j].empty() && !given[j][i].empty()) given[i][j] = mirror(given[j][i]);

  std::string out = "| | ";
  for (std::size_t j = 0; j < n; ++j) out += fmt::format("{} | ", j + 1);
  out += "\n|---|";
  for (std::size_t j = 0; j < n; ++j) out += "---|";
  out += "\n";
  auto md = md_cell;
  std::vector<std::pair<std::size_t, std::size_t>> diffs;
  for (std::size_t i = 0; i < n; ++i) {
    out += fmt::format("| {}. {} | ", i + 1, m.names[i]);
    for (std::size_t j = 0; j < n; ++j) {
      const std::string& c = m.cell[i][j];
      const std::string& g = given[i][j].empty() ? std::string("(blank)") : given[i][j];
      std::string base = c;
      if (!base.empty() && base.back() == '*') base.pop_back();
      if (base == g || i == j) {
        out += md(c) + " | ";
      } else {
        out += fmt::format("**{}** ({}) | ", md(c), md(g));
        if (i < j) diffs.emplace_back(i, j);
      }
    }
    out += "\n";
  }
  out += "\nEach cell is the computed relation of the row to the column; where the given matrix "
         "differs, the computed cell is bold and the given one follows in parentheses.\n\n";
  out += fmt::format("{} of {} pairs differ.\n\n", diffs.size(), n * (n - 1) / 2);
  differ = diffs.size();
  for (auto [i, j] : diffs) {
    const std::string &c = m.cell[i][j], &g = given[i][j];
    std::string why;
    if (c == "?" && g == "X")
      why = "given as never proposed together, but they are, and nothing decides between them";
    else if (c == "X")
      why = "never proposed together, so the given relation never applies";
    else if (g == "X")
      why = "given as never proposed together, but they are";
    else
      why = "the relation differs";
    out += fmt::format("- **{}** / **{}**: computed `{}`, given `{}`: {}. {}.\n", m.names[i], m.names[j], c,
                       g.empty() ? "(blank)" : g, why, m.why[i][j]);
  }
  return out;
}

}  // namespace norm
