// The table of codes is complete: every code the compiler's sources report
// (`.error("code"`, `.warning("code"`, `.note("code"`, `report(Severity::X,
// "code"`) is in it, at the severity it is reported with.
#include "compiler/diag/codes.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

TEST_CASE("every code the compiler reports is in the table of codes, with its severity") {
  const std::regex call(R"(\b(error|warning|note)\(\s*"([a-z0-9-]+)\")");
  const std::regex report(R"(report\(\s*Severity::(Error|Warning|Note),\s*"([a-z0-9-]+)\")");
  std::set<std::string> seen;
  for (const auto& e : std::filesystem::recursive_directory_iterator(NORM_SOURCE_DIR "/compiler")) {
    std::string name = e.path().filename().string();
    bool test = name.size() > 8 && name.compare(name.size() - 8, 8, "_test.cc") == 0;
    if (e.path().extension() != ".cc" || test) continue;
    std::ifstream in(e.path());
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    for (const std::regex* re : {&call, &report})
      for (std::sregex_iterator it(text.begin(), text.end(), *re), end; it != end; ++it) {
        std::string kind = (*it)[1], code = (*it)[2];
        for (char& ch : kind) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        INFO(e.path().string() << ": " << code);
        const norm::CodeInfo* c = norm::find_code(code);
        REQUIRE(c != nullptr);
        CHECK(kind == norm::severity_name(c->severity));
        seen.insert(code);
      }
  }
  CHECK(seen.size() > 40);
  // and nothing in the table is reported nowhere
  for (const norm::CodeInfo& c : norm::diagnostic_codes()) {
    INFO(c.code);
    CHECK(seen.count(std::string(c.code)) == 1);
  }
}
