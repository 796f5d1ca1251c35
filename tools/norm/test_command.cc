#include "tools/norm/test_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "compiler/diag/render.h"
#include "compiler/rete/build_network.h"
#include "compiler/rete/norm_tests.h"

namespace norm::cli {
namespace {

namespace fs = std::filesystem;

struct FileResult {
  std::string file;
  std::string error;  // did not compile (the diagnostics), or is not a .norm file
  std::vector<NormTestResult> tests;  // those -k selected
  std::vector<std::uint32_t> lines;
  std::size_t deselected = 0;
};

// The files to run: files as given, folders walked for .norm files (sorted,
// so the order is the same on every machine). "" or the error.
std::string expand(const std::vector<std::string>& given, std::vector<std::string>& out) {
  for (const std::string& g : given) {
    std::error_code ec;
    if (!fs::is_directory(g, ec)) {
      out.push_back(g);
      continue;
    }
    std::vector<std::string> found;
    for (fs::recursive_directory_iterator it(g, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".norm" && it->is_regular_file(ec)) found.push_back(it->path().string());
    if (ec) return fmt::format("norm: error: {}: {}\n", g, ec.message());
    if (found.empty()) return fmt::format("norm: error: {}: no .norm files in this folder\n", g);
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
  }
  return "";
}

bool selected(const std::string& name, const std::vector<std::string>& keywords) {
  if (keywords.empty()) return true;
  return std::any_of(keywords.begin(), keywords.end(),
                     [&](const std::string& k) { return name.find(k) != std::string::npos; });
}

FileResult run_file(const std::string& file, const TestArgs& args) {
  FileResult r;
  r.file = file;
  if (file.size() > 6 && file.compare(file.size() - 6, 6, ".normc") == 0) {
    r.error = file + ": a compiled network (.normc) keeps no tests: give the .norm file it was built from";
    return r;
  }
  SourceManager sm;
  DiagnosticBag diags;
  CompileOptions opts;
  opts.stdlib_dir = args.stdlib_dir;
  std::string error;
  BuiltNetwork b = build_network(file, sm, diags, error, opts);
  if (!b.program) {
    for (const Diagnostic& d : diags.all())
      if (d.severity == Severity::Error) r.error += render_text(d, sm, false);
    if (r.error.empty()) r.error = error;
    return r;
  }
  for (NormTestResult& t : run_norm_tests(*b.program, b.network, sm)) {
    if (!selected(t.name, args.keywords)) {
      ++r.deselected;
      continue;
    }
    r.lines.push_back(t.loc.line);
    r.tests.push_back(std::move(t));
  }
  return r;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // XML 1.0 has no place for other control characters.
        if (c < 0x20 && c != '\n' && c != '\t') out += fmt::format("\\x{:02x}", c);
        else out += static_cast<char>(c);
    }
  }
  return out;
}

void print_junit(const std::vector<FileResult>& files) {
  std::size_t tests = 0, failures = 0, errors = 0;
  for (const FileResult& f : files) {
    tests += f.error.empty() ? f.tests.size() : 1;
    errors += !f.error.empty();
    for (const NormTestResult& t : f.tests) failures += !t.passed;
  }
  fmt::print("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  fmt::print("<testsuites name=\"norm test\" tests=\"{}\" failures=\"{}\" errors=\"{}\">\n", tests, failures, errors);
  for (const FileResult& f : files) {
    std::string name = xml_escape(f.file);
    std::size_t failed = 0;
    for (const NormTestResult& t : f.tests) failed += !t.passed;
    fmt::print("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\">\n", name,
               f.error.empty() ? f.tests.size() : 1, failed, f.error.empty() ? 0 : 1);
    if (!f.error.empty())
      fmt::print("    <testcase classname=\"{}\" name=\"(compile)\" file=\"{}\">\n"
                 "      <error message=\"the file does not compile\" type=\"compile\">{}</error>\n"
                 "    </testcase>\n",
                 name, name, xml_escape(f.error));
    for (std::size_t i = 0; i < f.tests.size(); ++i) {
      const NormTestResult& t = f.tests[i];
      std::string head = fmt::format("    <testcase classname=\"{}\" name=\"{}\" file=\"{}\" line=\"{}\"", name,
                                     xml_escape(t.name), name, f.lines[i]);
      if (t.passed) fmt::print("{}/>\n", head);
      else
        fmt::print("{}>\n      <failure message=\"{}\" type=\"expect\">{}</failure>\n    </testcase>\n", head,
                   xml_escape(t.failure.substr(0, t.failure.find('\n'))), xml_escape(t.failure));
    }
    fmt::print("  </testsuite>\n");
  }
  fmt::print("</testsuites>\n");
}

}  // namespace

int run_test(const TestArgs& args) {
  std::vector<std::string> files;
  if (std::string e = expand(args.files, files); !e.empty()) return fmt::print(stderr, "{}", e), 2;
  std::vector<FileResult> results;
  for (const std::string& f : files) results.push_back(run_file(f, args));
  std::size_t passed = 0, failed = 0, broken = 0, deselected = 0;
  for (const FileResult& r : results) {
    deselected += r.deselected;
    broken += !r.error.empty();
    for (const NormTestResult& t : r.tests) (t.passed ? passed : failed) += 1;
  }
  if (args.format == "junit") {
    print_junit(results);
    return failed || broken ? 1 : 0;
  }
  for (const FileResult& r : results) {
    if (!r.error.empty()) fmt::print(stderr, "{}{}", r.error, r.error.back() == '\n' ? "" : "\n");
    for (const NormTestResult& t : r.tests)
      if (!t.passed) fmt::print("FAIL {}: {}\n  {}\n", r.file, t.name, t.failure);
      else if (args.verbose) fmt::print("PASS {}: {}\n", r.file, t.name);
  }
  fmt::print("{} passed, {} failed{}{}\n", passed, failed,
             deselected ? fmt::format(", {} deselected by -k", deselected) : "",
             broken ? fmt::format(", {} file{} did not compile", broken, broken == 1 ? "" : "s") : "");
  if (!args.keywords.empty() && passed + failed == 0)
    return fmt::print(stderr, "norm: error: -k selected no test\n"), 1;
  return failed || broken ? 1 : 0;
}

}  // namespace norm::cli
