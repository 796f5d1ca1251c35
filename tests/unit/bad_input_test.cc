// Hostile and broken input: each gives a clear error and a non-zero exit,
// never a crash or a hang. Runs the library and the `norm` binary.
#include <doctest/doctest.h>
#include <sys/wait.h>

#include <cctype>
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

// What a name from input becomes as a file name (docs: letters, digits,
// '.', '-' and '_' kept, anything else '_', no leading dot).
std::string safe_name_of(const std::string& name) {
  std::string out;
  for (char c : name) {
    bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || (c == '.' && !out.empty());
    out += keep ? c : '_';
  }
  return out;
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

namespace {
// `norm ARGS` in `dir`: its exit status and what it printed (stdout and stderr).
int run_cli(const fs::path& dir, const std::string& args, std::string& out) {
  fs::path log = dir / "cli.log";
  std::string cmd = "cd '" + dir.string() + "' && " + std::string(NORM_BINARY) + " " + args + " >'" + log.string() +
                    "' 2>&1";
  int st = std::system(cmd.c_str());
  std::ifstream in(log);
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
}  // namespace

TEST_CASE("no command overwrites its own input, and names from input data stay inside the output folder") {
  fs::path dir = scratch() / "overwrite";
  fs::remove_all(dir);
  fs::create_directories(dir / "deep" / "er");
  std::string src = NORM_SOURCE_DIR;
  fs::copy_file(src + "/norms/social-speed.norm", dir / "n.norm");
  for (const char* f : {"scenario-3.yaml", "office-map.yaml"})
    fs::copy_file(src + "/examples/office/" + f, dir / "deep" / "er" / f);
  const std::string norms = slurp(dir / "n.norm"), scenario = slurp(dir / "deep/er/scenario-3.yaml"),
                    map = slurp(dir / "deep/er/office-map.yaml");
  std::string out;

  CHECK(run_cli(dir, "build n.norm -o n.norm", out) == 1);
  CHECK(out == "norm: error: -o `n.norm` is also an input (`n.norm`): refusing to overwrite it\n");
  CHECK(run_cli(dir, "build n.norm -o ./n.norm", out) == 1);  // the same file, spelled otherwise
  CHECK(run_cli(dir, "sim deep/er/scenario-3.yaml --record deep/er/scenario-3.yaml --duration 1", out) == 1);
  CHECK(out.find("--record `deep/er/scenario-3.yaml` is also an input") != std::string::npos);
  CHECK(run_cli(dir, "sim deep/er/scenario-3.yaml --frames deep/er/office-map.yaml --duration 1", out) == 1);
  CHECK(out.find("--frames `deep/er/office-map.yaml` is also an input (`deep/er/office-map.yaml`)") !=
        std::string::npos);
  CHECK(run_cli(dir, "experiment -q --no-report --seeds 1 --systems baseline-slow --norms n.norm "
                     "deep/er/scenario-3.yaml --results-md n.norm",
                out) == 1);
  CHECK(out.find("--results-md `n.norm` is also an input") != std::string::npos);
  CHECK(slurp(dir / "n.norm") == norms);
  CHECK(slurp(dir / "deep/er/scenario-3.yaml") == scenario);
  CHECK(slurp(dir / "deep/er/office-map.yaml") == map);

  // A scenario named to climb out of the output folder: its traces stay in it.
  std::string evil = scenario;
  std::size_t at = evil.find("name: office-3");
  REQUIRE(at != std::string::npos);
  evil.replace(at, 14, "name: \"../../../pwned\"");
  write(dir / "deep/er/evil.yaml", evil);
  CHECK(run_cli(dir / "deep", "experiment -q --no-report --traces --seeds 1 --systems baseline-slow --samples 50 "
                              "--norms ../n.norm er/evil.yaml -o out",
                out) == 0);
  CHECK(fs::exists(dir / "deep/out/traces/_._.._.._pwned-baseline-slow-1.csv"));
  std::size_t traces = 0, outside = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    bool in_out = e.path().string().rfind((dir / "deep/out/").string(), 0) == 0;
    outside += !in_out;
    traces += e.path().parent_path() == dir / "deep/out/traces";
  }
  CHECK(traces == 1);   // that one trace
  CHECK(outside == 0);  // and nothing written outside deep/out (its tables are in it)
  // An absolute name: made a file name inside the folder too.
  std::string absolute = (fs::temp_directory_path() / ("norm-abs-pwned-" + std::to_string(::getpid()))).string();
  std::string abs_scenario = scenario;
  abs_scenario.replace(at, 14, "name: \"" + absolute + "\"");
  write(dir / "deep/er/abs.yaml", abs_scenario);
  CHECK(run_cli(dir / "deep", "experiment -q --no-report --traces --seeds 1 --systems baseline-slow --samples 50 "
                              "--norms ../n.norm er/abs.yaml -o abs-out",
                out) == 0);
  CHECK(fs::exists(dir / "deep/abs-out/traces" / (safe_name_of(absolute) + "-baseline-slow-1.csv")));
  CHECK_FALSE(fs::exists(absolute + "-baseline-slow-1.csv"));
  CHECK_FALSE(fs::exists(absolute));
  fs::remove_all(dir);
}

TEST_CASE("numbers that would overflow a conversion are refused with a message") {
  fs::path dir = scratch() / "numbers";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string src = NORM_SOURCE_DIR, out;
  CHECK(run_cli(dir, "sim " + src + "/examples/office/scenario-3.yaml --duration inf", out) == 2);
  CHECK(out.find("--duration must be a finite number") != std::string::npos);
  CHECK(run_cli(dir, "sim " + src + "/examples/office/scenario-3.yaml --duration nan", out) == 2);
  // a run record whose seed is negative, NaN-like or beyond 2^53: refused, not cast
  std::string record = slurp(src + "/tests/golden/experiment-merge/shard-1.jsonl");
  record = record.substr(0, record.find('\n'));
  for (const char* seed : {"-1", "1e30", "1.5"}) {
    std::string bad = record;
    std::size_t at = bad.find("\"seed\":1,");
    REQUIRE(at != std::string::npos);
    bad.replace(at, 9, std::string("\"seed\":") + seed + ",");
    write(dir / "bad.jsonl", bad + "\n");
    CAPTURE(seed);
    CHECK(run_cli(dir, "experiment merge bad.jsonl", out) == 1);
    CHECK(out.find("bad.jsonl:1: error: `seed` must be a whole number from 0 to 2^53") != std::string::npos);
  }
  fs::remove_all(dir);
}
