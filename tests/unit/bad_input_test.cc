// Hostile and broken input: each gives a clear error and a non-zero exit,
// never a crash or a hang. Runs the library and the `norm` binary.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "compiler/sema/compile.h"

namespace fs = std::filesystem;
using namespace norm;

namespace {

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("norm-bad-input-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::vector<std::string> codes_of(const fs::path& p) {
  SourceManager sm;
  DiagnosticBag bag;
  auto prog = compile_file(p.string(), sm, bag);
  CHECK_FALSE(prog.has_value());
  std::vector<std::string> out;
  for (const auto& d : bag.all()) out.push_back(d.code);
  return out;
}

// Exit status of `norm check FILE`; -1 when it died of a signal.
int cli_status(const fs::path& p) {
  std::string cmd = std::string(NORM_BINARY) + " check '" + p.string() + "' >/dev/null 2>&1";
  int st = std::system(cmd.c_str());
  if (WIFSIGNALED(st)) return -1;
  return WEXITSTATUS(st);
}

}  // namespace

TEST_CASE("bad files are refused with one clear error") {
  fs::path dir = scratch();

  write(dir / "empty.norm", "");
  CHECK(codes_of(dir / "empty.norm") == std::vector<std::string>{"empty-file"});
  write(dir / "comments.norm", "# only a comment\n\n");
  CHECK(codes_of(dir / "comments.norm") == std::vector<std::string>{"empty-file"});

  std::string binary = "norm x\n";
  for (int i = 0; i < 4096; ++i) binary += static_cast<char>((i * 7919) & 0xff);
  write(dir / "binary.norm", binary);
  CHECK(codes_of(dir / "binary.norm") == std::vector<std::string>{"not-text"});

  std::string big;
  std::string line = "const c = 1.0 m   # padding padding padding padding padding padding\n";
  while (big.size() < 10u * 1000 * 1000) big += line;
  write(dir / "big.norm", big);
  CHECK(codes_of(dir / "big.norm") == std::vector<std::string>{"file-too-large"});

  std::string deep = "operator x ";
  deep += std::string(100000, '(') + std::string(100000, ')');
  write(dir / "deep.norm", deep);
  CHECK(codes_of(dir / "deep.norm") == std::vector<std::string>{"too-deep"});
  std::string braces = "enum e " + std::string(100000, '{');
  write(dir / "braces.norm", braces);
  CHECK(codes_of(dir / "braces.norm") == std::vector<std::string>{"too-deep"});

  CHECK(codes_of(dir / "missing.norm") == std::vector<std::string>{"file-not-found"});
  fs::create_directories(dir / "folder.norm");
  CHECK(codes_of(dir / "folder.norm") == std::vector<std::string>{"not-a-file"});

  write(dir / "a.norm", "norm a\nimport b\nconst x = 1\n");
  write(dir / "b.norm", "norm b\nimport c\n");
  write(dir / "c.norm", "norm c\nimport a\n");
  auto cyc = codes_of(dir / "a.norm");
  CHECK(cyc == std::vector<std::string>{"import-cycle"});

  for (const char* f : {"empty.norm", "binary.norm", "big.norm", "deep.norm", "braces.norm",
                        "missing.norm", "folder.norm", "a.norm"})
    CHECK_MESSAGE(cli_status(dir / f) == 1, f);
  fs::remove_all(dir);
}

TEST_CASE("an import cycle names every link") {
  fs::path dir = scratch();
  write(dir / "a.norm", "norm a\nimport b\n");
  write(dir / "b.norm", "norm b\nimport a\n");
  SourceManager sm;
  DiagnosticBag bag;
  CHECK_FALSE(compile_file((dir / "a.norm").string(), sm, bag));
  REQUIRE(bag.all().size() == 1);
  const Diagnostic& d = bag.all()[0];
  CHECK(d.code == "import-cycle");
  CHECK(d.loc.line == 2);
  REQUIRE(d.notes.size() == 1);
  CHECK(d.notes[0].message.find("b.norm") != std::string::npos);
  fs::remove_all(dir);
}
