// The `norm` command: a thin front over the libraries.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstring>
#include <optional>

#include "compiler/diag/diagnostic.h"
#include "tools/norm/check_command.h"
#include "tools/norm/cli_front.h"
#include "tools/norm/experiment_command.h"
#include "tools/norm/runtime_commands.h"
#include "tools/norm/sim_command.h"
#include "tools/norm/soar_command.h"
#include "tools/norm/test_command.h"

namespace {

// Pulls the compiler-style warning flags (-Werror, -Werror=CODE, -Wno-CODE,
// -WCODE) out of argv before CLI11 sees them.
bool take_warning_flags(std::vector<std::string>& args, norm::DiagnosticOptions& opts,
                        std::vector<std::string>& taken, std::string& bad) {
  std::vector<std::string> rest;
  for (const std::string& a : args) {
    if (a.rfind("-W", 0) != 0) {
      rest.push_back(a);
      continue;
    }
    taken.push_back(a);
    std::string w = a.substr(2);
    if (w.empty()) {
      bad = a;
      return false;
    }
    if (w == "error") opts.warnings_as_errors = true;
    else if (w.rfind("error=", 0) == 0) opts.per_code[w.substr(6)] = norm::Severity::Error;
    else if (w.rfind("no-", 0) == 0) opts.per_code[w.substr(3)] = std::nullopt;
    else if (w.rfind("note=", 0) == 0) opts.per_code[w.substr(5)] = norm::Severity::Note;
    else if (!w.empty() && w[0] != '-') opts.per_code[w] = norm::Severity::Warning;
    else {
      bad = a;
      return false;
    }
  }
  args = rest;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  norm::cli::CheckArgs check;
  std::string bad;
  std::vector<std::string> warning_flags;
  if (!take_warning_flags(args, check.diag, warning_flags, bad)) {
    fmt::print(stderr, "{}", norm::cli::check_warning_flag(bad));
    return 2;
  }

  CLI::App app{"norm: compile, check and run social norms for mobile robots", "norm"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "norm 0.1.0");

  CLI::App* cmd_check = app.add_subcommand(
      "check", "Check .norm files: syntax, names, types, units, variables.\n"
               "Warning flags: -Werror, -Werror=CODE, -Wno-CODE, -WCODE (as a C compiler's).");
  cmd_check->add_option("files", check.files, ".norm files to check (.soar files are imported first)")->required();
  cmd_check->add_option("--format", check.format,
                        "Diagnostics as text (stderr), json (stdout, one object a line) or sarif (SARIF 2.1.0 on stdout)")
      ->check(CLI::IsMember({"text", "json", "sarif", "dot"}));
  cmd_check->add_flag_callback("--no-analysis", [&] { check.analysis = false; },
                               "Skip the preference analysis (conflict, missing, gap, ...)");
  cmd_check->add_flag("--stats", check.stats, "Print the size and time of the preference analysis");
  cmd_check
      ->add_option(
          "--analysis-mode", check.analysis_mode,
          "full: every region (exact; grows exponentially with unrelated operators); pairwise: "
          "targeted queries (every finding real, X cells exact, nothing claimed absent); auto "
          "(default): pairwise above 40 operators")
      ->check(CLI::IsMember({"auto", "full", "pairwise"}));
  cmd_check->add_option("--analysis-budget", check.analysis_budget,
                        "Search steps the analysis may take (deterministic; default 2000000, about 2 s)");
  cmd_check->add_option("--dump", check.dump,
                        "Print the checked program (ast) or its RETE network (rete; --format=dot for Graphviz)")
      ->check(CLI::IsMember({"ast", "rete"}));
  cmd_check->add_option("--stdlib", check.stdlib_dir, "Read std.* modules from this folder instead of the embedded ones");
  cmd_check->add_option("--schema", check.soar_schema,
                        "For .soar files (imported first, as `norm import soar` does): the norm module or file that "
                        "declares their input-link and output-link (default: inferred)");

  norm::cli::MatrixArgs matrix;
  CLI::App* cmd_matrix = app.add_subcommand(
      "matrix", "Print the decision matrix of a norm file (the thesis's Table II, computed):\n"
                "> < = from the preferences, X never proposed together, ? missing, ! contradicting.");
  cmd_matrix->add_option("file", matrix.file, "the .norm file")->required();
  cmd_matrix->add_option("--format", matrix.format, "text, markdown, csv, json or html (tooltips give witnesses)")
      ->check(CLI::IsMember({"text", "markdown", "csv", "json", "html"}));
  cmd_matrix->add_flag_callback("--html", [&] { matrix.format = "html"; }, "Same as --format=html");
  cmd_matrix->add_option("--stdlib", matrix.stdlib_dir, "Read std.* modules from this folder");
  cmd_matrix->add_option("--compare", matrix.compare,
                         "Compare with a hand-made matrix (CSV as --format=csv writes it); prints Markdown");

  norm::cli::BuildArgs build;
  CLI::App* cmd_build = app.add_subcommand("build", "Compile a .norm file to a .normc network the runtime loads");
  cmd_build->add_option("file", build.file, "the .norm file")->required();
  cmd_build->add_option("-o,--output", build.out, "the .normc file (default: beside the input)");
  cmd_build->add_option("--stdlib", build.stdlib_dir, "Read std.* modules from this folder");

  norm::cli::RunArgs run;
  CLI::App* cmd_run = app.add_subcommand(
      "run", "Run the decision cycle over perception frames: one JSON object a line, e.g.\n"
             "  {\"time\": 0.05, \"environment\": {\"topology\": \"open\", \"density\": \"sparse\"},\n"
             "   \"agent\": [{\"id\": 1, \"target\": true, \"interaction\": \"following\", \"distance\": 6.0}]}\n"
             "Numbers are in SI units (m, s, m/s, rad). One decision is printed per frame.");
  cmd_run->add_option("file", run.file, "the .norm or .normc file")->required();
  cmd_run->add_option("--facts", run.facts, "perception frames, JSON Lines (- for stdin)")->required();
  cmd_run->add_option("--format", run.format, "text (default) or jsonl")->check(CLI::IsMember({"text", "jsonl"}));
  cmd_run->add_flag("--trace", run.trace, "Print the working memory and the preference chain each cycle");
  cmd_run->add_option("--explain", run.explain, "Explain an operator each cycle: which conditions match, which fails");
  cmd_run->add_flag("--timing", run.timing, "jsonl: add each step's time in nanoseconds");
  cmd_run->add_option("--seed", run.seed, "Seed of the selection among indifferent operators");
  cmd_run->add_flag("--jit", run.jit,
                    "Compile the network's alpha tests to native code (LLVM) first");
  cmd_run->add_flag("--ignore-unknown", run.ignore_unknown,
                    "Leave out inputs and attributes the schema does not have (a warning once per key) instead of "
                    "refusing the frame; `header` and `stamp` (a bridge's) are always accepted");
  cmd_run->add_option("--stdlib", run.stdlib_dir, "Read std.* modules from this folder");

  norm::cli::TestArgs test;
  CLI::App* cmd_test = app.add_subcommand("test", "Run the `test` blocks of .norm files");
  cmd_test->add_option("files", test.files, ".norm files, or folders to search for them")->required();
  cmd_test->add_option("-k", test.keywords, "Only the tests whose name contains this text (repeatable: any of them)");
  cmd_test->add_option("--format", test.format, "text (default) or junit (JUnit XML on stdout, for CI servers)")
      ->check(CLI::IsMember({"text", "junit"}));
  cmd_test->add_flag("-v,--verbose", test.verbose, "List the tests that pass too");
  cmd_test->add_option("--stdlib", test.stdlib_dir, "Read std.* modules from this folder");

  norm::cli::ExportArgs exp_soar;
  CLI::App* cmd_export = app.add_subcommand("export", "Write a norm base in another system's language");
  CLI::App* cmd_export_soar = cmd_export->add_subcommand(
      "soar", "Write a checked norm base as Soar 9.6 productions (docs/soar.md): FILE.soar, schema.norm and a "
              "README.md that gives the input-link layout");
  cmd_export_soar->add_option("file", exp_soar.file, "the .norm file")->required();
  cmd_export_soar->add_option("-o,--output", exp_soar.out, "the folder to write (- : only the productions, on standard output)")->required();
  cmd_export_soar->add_option("--stdlib", exp_soar.stdlib_dir, "Read std.* modules from this folder");

  norm::cli::ImportArgs imp_soar;
  CLI::App* cmd_import = app.add_subcommand("import", "Read another system's rules as a norm base");
  CLI::App* cmd_import_soar = cmd_import->add_subcommand(
      "soar", "Read Soar operator code (proposals, comparison rules, apply rules, elaborations) as a norm base; "
              "what cannot be translated is reported by FILE:LINE");
  cmd_import_soar->add_option("files", imp_soar.files, ".soar files")->required();
  cmd_import_soar->add_option("-o,--output", imp_soar.out, "the .norm file to write (default: standard output)");
  cmd_import_soar->add_option("--schema", imp_soar.schema,
                              "the norm module (std.perception) or .norm file that declares the input-link and "
                              "output-link (default: inferred from the attributes the productions use)");
  cmd_import_soar->add_option("--name", imp_soar.name, "the module name to write (default: the output's name)");
  cmd_import_soar->add_option("--stdlib", imp_soar.stdlib_dir, "Read std.* modules from this folder");

  norm::cli::SimArgs sim;
  CLI::App* cmd_sim = app.add_subcommand(
      "sim", "Run a scenario's crowd (YAML, docs/scenarios.md); write trajectories and perception frames");
  cmd_sim->add_option("scenario", sim.scenario, "the scenario file")->required();
  cmd_sim->add_flag("--no-robot", sim.no_robot, "People only: the robot is not there");
  cmd_sim->add_option("--record", sim.record, "Write positions and velocities, JSON Lines");
  cmd_sim->add_option("--frames", sim.frames,
                      "Write the perception frames seen from the robot (for `norm run --facts`), JSON Lines");
  cmd_sim->add_option("--every", sim.every, "Seconds between records (default 0.1)");
  cmd_sim->add_option("--duration", sim.duration, "Seconds to simulate (default: the scenario's)");
  cmd_sim->add_flag("--timing", sim.timing, "Print the computing time per step");
  cmd_sim->add_flag("--hash", sim.hash, "Print a hash of the final state (the same seed gives the same hash)");

  norm::cli::ExperimentArgs experiment;
  CLI::App* cmd_exp = app.add_subcommand(
      "experiment",
      "Run scenarios x systems x seeds in closed loop (norms -> navigator -> robot in the crowd) "
      "and print\n"
      "Table III. Systems: baseline-slow (0.4 m/s), baseline-fast (1.0 m/s), norms, norms-smooth.\n"
      "Metrics: docs/metrics.md. `norm experiment merge FILES` joins the records of shards.");
  cmd_exp->add_option("scenarios", experiment.scenarios,
                      "scenario files (default: examples/office/scenario-0..5.yaml)");
  cmd_exp->add_option("--systems", experiment.systems,
                      "comma-separated systems (default: all four)");
  cmd_exp->add_option("--seeds", experiment.seeds, "seeds per scenario and system (default 3)");
  cmd_exp->add_option("--norms", experiment.norms,
                      "the .norm file of the norm systems and of the reference speed "
                      "(default norms/social-speed.norm)");
  cmd_exp->add_option("--reference-norms", experiment.reference_norms,
                      "the .norm file whose ^max-speed the violations are measured against, run beside the "
                      "driving norms (default: the --norms file), so that two norm bases are compared on one "
                      "reference");
  cmd_exp->add_option("-j,--jobs", experiment.jobs, "runs at once (default: one per core)");
  cmd_exp->add_option("--shard", experiment.shard,
                      "K/N: run only the K-th of N interleaved parts of the sweep; `auto` (the default inside a "
                      "Slurm job array): K and N from SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT; "
                      "`auto/N`: K from SLURM_ARRAY_TASK_ID (to rerun some tasks of an N-shard sweep)");
  cmd_exp->add_option("-o,--out-dir", experiment.out_dir,
                      "folder of results.jsonl, report.html and traces/ (default norm-results)");
  cmd_exp->add_option("--format", experiment.format, "tables as text, markdown, csv or json")
      ->check(CLI::IsMember({"text", "markdown", "csv", "json"}));
  cmd_exp->add_flag_callback("--no-report", [&] { experiment.report = false; },
                             "Do not write OUT-DIR/report.html (plots and replay of every run)");
  cmd_exp->add_flag("--traces", experiment.traces,
                    "Write each run's control cycles as CSV in OUT-DIR/traces/");
  cmd_exp->add_flag("--trace-people", experiment.trace_people,
                    "With --traces: also the robot's and every person's position each cycle, "
                    "OUT-DIR/traces/RUN-people.jsonl");
  cmd_exp->add_option("--nav-params", experiment.nav_params,
                      "the navigator's parameters as a Nav2 parameter file (controller_server's MPPI block, its "
                      "critics, velocity_smoother; docs/navigation.md); default examples/office/nav2_params.yaml");
  cmd_exp->add_option("--samples", experiment.samples,
                      "MPPI samples per cycle (default: the parameter file's batch_size, 1000 as Nav2)");
  cmd_exp->add_option("--decision-every", experiment.decision_every,
                      "control cycles per decision (default 1)");
  cmd_exp->add_option("--control-rate", experiment.control_rate,
                      "Hz of the controller and the base's commands (default: the parameter file's "
                      "controller_frequency, 20 as Nav2's); the simulation steps at "
                      "the scenario's time_step, so a period shorter than it is rounded up to it");
  cmd_exp->add_option("--noise", experiment.noise,
                      "perception: standard deviation of distance errors, m");
  cmd_exp->add_option("--miss", experiment.miss,
                      "perception: chance a person is missed in a frame");
  cmd_exp->add_flag("-q,--quiet", experiment.quiet, "No progress");
  cmd_exp->add_flag("--resume", experiment.resume,
                    "Skip the runs whose records an interrupted (or finished) attempt at the same sweep left in "
                    "OUT-DIR/results.jsonl.partial (or results.jsonl)");
  cmd_exp->add_flag("--jit", experiment.jit,
                    "The norms' network in native code (LLVM): the same results");
  cmd_exp->add_option("--calibration", experiment.calibration,
                      "brisk (default): the scenarios as written, the followed person at 0.8 m/s waiting for the "
                      "robot beyond 6 m; thesis: the person at 0.3 m/s, never waiting, as the thesis states")
      ->check(CLI::IsMember({"brisk", "thesis"}));
  cmd_exp->add_option("--nav-perception", experiment.nav_perception,
                      "truth (default): the navigator sees every person where they are; shared: only through the "
                      "norms' perception (line of sight, --noise, --miss)")
      ->check(CLI::IsMember({"truth", "shared"}));
  cmd_exp->add_option("--thesis", experiment.thesis,
                      "CSV of the thesis's Table III (examples/office/thesis-table3.csv): print our rows beside it "
                      "and whether the orderings it reports hold");
  cmd_exp->add_option("--results-md", experiment.results_md,
                      "Also write the tables as Markdown to this file");
  norm::cli::MergeArgs merge;
  CLI::App* cmd_merge =
      cmd_exp->add_subcommand("merge", "Join run records (results*.jsonl) and print the tables");
  cmd_merge->add_option("files", merge.files, "JSON Lines files of `norm experiment`")->required();
  cmd_merge->add_option("--format", merge.format, "text, markdown, csv or json")
      ->check(CLI::IsMember({"text", "markdown", "csv", "json"}));
  cmd_merge->add_option("--thesis", merge.thesis, "CSV of the thesis's Table III: our rows beside it");
  cmd_merge->add_option("-o,--output", merge.output,
                        "Also write the joined records, in the sweep's order, to this JSON Lines file");

  if (std::optional<int> rc = norm::cli::front(app, args, warning_flags)) return *rc;
  std::vector<const char*> cargv = {argv[0]};
  for (const std::string& a : args) cargv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(cargv.size()), cargv.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return norm::cli::parse_error(app, args, e);
  }
  if (cmd_check->parsed()) {
    if (check.format == "dot" && check.dump != "rete") {
      fmt::print(stderr, "norm: --format=dot goes with --dump=rete (diagnostics are text, json or sarif)\n");
      return 2;
    }
    if (check.dump == "rete") {
      int status = 0;
      for (const std::string& f : check.files)
        status = std::max(status, norm::cli::dump_rete(f, check.format, check.stdlib_dir));
      return status;
    }
    return norm::cli::run_check(check);
  }
  if (cmd_build->parsed()) return norm::cli::run_build(build);
  if (cmd_export_soar->parsed()) return norm::cli::run_export_soar(exp_soar);
  if (cmd_import_soar->parsed()) return norm::cli::run_import_soar(imp_soar);
  if (cmd_export->parsed())
    return fmt::print(stderr, "norm: error: norm export: name what to write: `norm export soar FILE.norm -o DIR`\n"), 2;
  if (cmd_import->parsed())
    return fmt::print(stderr, "norm: error: norm import: name what to read: `norm import soar FILE.soar... -o OUT.norm`\n"), 2;
  if (cmd_run->parsed()) return norm::cli::run_run(run);
  if (cmd_test->parsed()) return norm::cli::run_test(test);
  if (cmd_sim->parsed()) return norm::cli::run_sim(sim);
  if (cmd_matrix->parsed()) return norm::cli::run_matrix(matrix);
  if (cmd_merge->parsed()) return norm::cli::run_merge(merge);
  if (cmd_exp->parsed()) {
    if (experiment.trace_people && !experiment.traces)
      return fmt::print(stderr, "norm: error: --trace-people goes with --traces\n"), 2;
    experiment.norms_default = cmd_exp->count("--norms") == 0;
    experiment.nav_params_default = cmd_exp->count("--nav-params") == 0;
    experiment.samples_given = cmd_exp->count("--samples") > 0;
    experiment.control_rate_given = cmd_exp->count("--control-rate") > 0;
    std::string line = "norm";
    for (const std::string& a : args) line += " " + a;
    return norm::cli::run_experiment(experiment, line);
  }
  return 2;
}
