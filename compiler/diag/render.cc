#include "compiler/diag/render.h"

#include "compiler/diag/printable.h"
#include "compiler/diag/utf8.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace norm {
namespace {

std::string place(const Loc& loc, const SourceManager& sm) {
  if (loc.file == kNoFile || loc.file >= sm.size()) return "norm";
  if (loc.line == 0) return sm.path(loc.file);
  return fmt::format("{}:{}:{}", sm.path(loc.file), loc.line, loc.col);
}

// A source line safe to print: control bytes and broken UTF-8 become '?',
// one per code point, so the caret columns still line up.
std::string printable_line(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = utf8_length(s, i);
    bool ok = n != 0;
    bool c1 = n == 2 && c == 0xc2 && static_cast<unsigned char>(s[i + 1]) < 0xa0;  // U+0080-U+009F
    if (!ok || c1 || (n == 1 && ((c < 0x20 && c != '\t') || c == 0x7f))) {
      out += '?';
      i += ok ? n : 1;
      continue;
    }
    out.append(s.substr(i, n));
    i += n;
  }
  return out;
}

// The source line and a caret line under the range. Tabs in the source are
// repeated in the caret line so the caret stays aligned.
std::string excerpt(const Loc& loc, const SourceManager& sm) {
  if (!loc.known() || loc.file >= sm.size()) return {};
  std::string text = printable_line(sm.line(loc.file, loc.line));
  std::string out = fmt::format("{:>5} | {}\n      | ", loc.line, text);
  // Walk code points up to the column, copying tabs.
  std::uint32_t cp = 1;
  for (std::size_t i = 0; i < text.size() && cp < loc.col; ++i) {
    auto c = static_cast<unsigned char>(text[i]);
    if ((c & 0xC0) == 0x80) continue;  // continuation byte
    out += (c == '\t') ? '\t' : ' ';
    ++cp;
  }
  while (cp < loc.col) {  // past the end of the line (an error at EOF)
    out += ' ';
    ++cp;
  }
  out += '^';
  for (std::uint32_t i = 1; i < loc.len; ++i) out += '~';
  out += '\n';
  return out;
}

}  // namespace

std::string render_text(const Diagnostic& d, const SourceManager& sm, bool color) {
  const char* sev_color = d.severity == Severity::Error     ? "\x1b[1;31m"
                          : d.severity == Severity::Warning ? "\x1b[1;35m"
                                                            : "\x1b[1;36m";
  std::string out = fmt::format("{}: {}{}:{} {} [{}]\n", place(d.loc, sm), color ? sev_color : "",
                                severity_name(d.severity), color ? "\x1b[0m" : "", printable(d.message),
                                d.code);
  out += excerpt(d.loc, sm);
  for (const Note& n : d.notes) {
    out += fmt::format("{}: note: {}\n", place(n.loc, sm), printable(n.message));
    out += excerpt(n.loc, sm);
  }
  if (!d.fixit.empty()) out += fmt::format("  fix: {}\n", d.fixit);
  return out;
}

std::string render_json(const Diagnostic& d, const SourceManager& sm) {
  auto loc_json = [&](const Loc& l) {
    nlohmann::json j = nlohmann::json::object();
    if (l.file != kNoFile && l.file < sm.size()) j["file"] = sm.path(l.file);
    if (l.known()) {
      j["line"] = l.line;
      j["column"] = l.col;
      j["length"] = l.len;
    }
    return j;
  };
  nlohmann::json j;
  j["severity"] = severity_name(d.severity);
  j["code"] = d.code;
  j["message"] = d.message;
  j["location"] = loc_json(d.loc);
  j["notes"] = nlohmann::json::array();
  for (const Note& n : d.notes)
    j["notes"].push_back({{"message", n.message}, {"location", loc_json(n.loc)}});
  if (!d.fixit.empty()) j["fixit"] = d.fixit;
  // Replace invalid UTF-8 (from a binary file) instead of throwing.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string render_summary(const DiagnosticBag& bag) {
  std::size_t e = bag.error_count(), w = bag.warning_count();
  if (e == 0 && w == 0) return {};
  auto plural = [](std::size_t n, const char* word) {
    return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
  };
  if (e && w) return plural(e, "error") + ", " + plural(w, "warning");
  return e ? plural(e, "error") : plural(w, "warning");
}

}  // namespace norm
