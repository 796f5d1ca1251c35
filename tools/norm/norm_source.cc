#include "tools/norm/norm_source.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace norm::cli {
namespace {

bool ends_with(const std::string& s, const char* suffix) {
  std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// The first bytes of a regular file ("" when it cannot be read: the
// compiler's own reader then says why).
std::string head_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char buf[256];
  in.read(buf, sizeof buf);
  return std::string(buf, static_cast<std::size_t>(in.gcount()));
}

}  // namespace

bool is_stdin(const std::string& arg) { return arg == "-" || arg == "/dev/stdin"; }

std::string not_norm_source(const std::string& path, bool normc_ok) {
  if (is_stdin(path) || ends_with(path, ".norm")) return "";
  std::string head = head_of(path);
  auto say = [&](const std::string& what) { return fmt::format("norm: error: {}: this is {}\n", path, what); };
  if (head.compare(0, 6, std::string("NORMC\x1a", 6)) == 0 || ends_with(path, ".normc"))
    return normc_ok ? "" : say("a compiled network (.normc): `norm run` loads it; this command wants the .norm source");
  std::size_t first = head.find_first_not_of(" \t\r\n");
  char c = first == std::string::npos ? '\0' : head[first];
  if (ends_with(path, ".yaml") || ends_with(path, ".yml"))
    return say("a YAML file (a scenario or a map?): `norm sim` and `norm experiment` read scenarios; this command "
               "wants a .norm file");
  if (ends_with(path, ".xml") || head.compare(first == std::string::npos ? 0 : first, 5, "<?xml") == 0)
    return say("an XML file (a pedsim scenario?): `norm sim` and `norm experiment` read it; this command wants a "
               ".norm file");
  if (ends_with(path, ".jsonl") || ends_with(path, ".json") || c == '{')
    return say("JSON (perception frames?): `norm run FILE.norm --facts` reads them; this command wants a .norm "
               "file");
  if (ends_with(path, ".csv")) return say("a CSV table: `norm matrix FILE.norm --compare` reads one");
  if (ends_with(path, ".soar"))
    return say("Soar productions: `norm check` checks them and `norm import soar` translates them; this command "
               "wants a .norm file");
  if (head.find('\0') != std::string::npos) return say("binary data, not norm source");
  return "";
}

std::optional<Program> compile_arg(const std::string& arg, SourceManager& sm, DiagnosticBag& diags,
                                   const CompileOptions& opts) {
  if (!is_stdin(arg)) return compile_file(arg, sm, diags, opts);
  std::string text;
  char buf[1 << 16];
  while (true) {
    ssize_t n = ::read(0, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      diags.error("file-not-found", Loc{}, fmt::format("cannot read standard input: {}", std::strerror(errno)));
      return std::nullopt;
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > opts.max_file_bytes) {
      diags.error("file-too-large", Loc{},
                  fmt::format("standard input is over the limit of {:.1f} MiB",
                              static_cast<double>(opts.max_file_bytes) / (1 << 20)));
      return std::nullopt;
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
  return compile_source("<stdin>", std::move(text), sm, diags, opts);
}

}  // namespace norm::cli
