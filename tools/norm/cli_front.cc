#include "tools/norm/cli_front.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cctype>

#include "compiler/diag/codes.h"
#include "compiler/diag/suggest.h"

namespace norm::cli {
namespace {

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// One line a command, as git and cargo list theirs.
std::string summary(const CLI::App& cmd) {
  static const std::vector<std::pair<std::string, std::string>> lines = {
      {"check", "check .norm files: names, types, units, and the preference analysis"},
      {"matrix", "the decision matrix of a norm file (the thesis's Table II, computed)"},
      {"build", "compile a .norm file to a .normc network"},
      {"run", "run the decision cycle over perception frames (JSON Lines)"},
      {"test", "run the `test` blocks of .norm files"},
      {"export", "export soar: a checked norm base as Soar 9.6 productions"},
      {"import", "import soar: Soar operator code as a norm base (`norm check` reads .soar too)"},
      {"sim", "run a scenario's crowd; write trajectories and perception frames"},
      {"experiment", "scenarios x systems x seeds in closed loop: Table III and a report"}};
  for (const auto& [name, line] : lines)
    if (name == cmd.get_name()) return line;
  return first_line(cmd.get_description());
}

void print_commands(const CLI::App& app) {
  fmt::print("{}\n\nUsage: norm COMMAND [OPTIONS] [ARGS]\n\nCommands:\n", app.get_description());
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    fmt::print("  {:<12} {}\n", sub->get_name(), summary(*sub));
  fmt::print("\n`norm help COMMAND` (or `norm COMMAND --help`) lists a command's options; `norm --version`.\n");
}

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

const CLI::App* find_command(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->get_name() == name) return sub;
  return nullptr;
}

// A command that only groups others (`norm export soar`): it has no
// positional argument of its own.
bool takes_only_commands(const CLI::App& cmd) {
  if (command_names(cmd).empty()) return false;
  for (const CLI::Option* o : cmd.get_options())
    if (o->get_positional()) return false;
  return true;
}

int unknown_command(const CLI::App& app, const std::string& name) {
  fmt::print(stderr, "norm: error: unknown command `{}`{}\n(`norm help` lists the commands)\n", name,
             did_you_mean(name, command_names(app)));
  return 2;
}

// `norm help [COMMAND [SUBCOMMAND]]`.
int help(const CLI::App& app, const std::vector<std::string>& args) {
  if (args.size() == 1) return print_commands(app), 0;
  const CLI::App* cmd = find_command(app, args[1]);
  if (!cmd) return unknown_command(app, args[1]);
  if (args.size() > 2) {
    const CLI::App* sub = find_command(*cmd, args[2]);
    if (!sub) {
      fmt::print(stderr, "norm: error: `norm {}` has no command `{}`{}\n", args[1], args[2],
                 did_you_mean(args[2], command_names(*cmd)));
      return 2;
    }
    cmd = sub;
  }
  fmt::print("{}", cmd->help());
  return 0;
}

struct Options {
  std::vector<std::string> names;  // "--format", "-o", ...
  const CLI::Option* find(const CLI::App& cmd, const std::string& name) const {
    for (const CLI::Option* o : cmd.get_options()) {
      for (const std::string& l : o->get_lnames())
        if (name == "--" + l) return o;
      for (const std::string& s : o->get_snames())
        if (name == "-" + s) return o;
    }
    return nullptr;
  }
};

bool looks_like_number(const std::string& a) {
  return a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.');
}

// The options of `cmd` in `args` (from `from` on), each one it has; "" or
// the error.
std::string check_options(const CLI::App& cmd, const std::string& path, const std::vector<std::string>& args,
                          std::size_t from) {
  Options opts;
  for (const CLI::Option* o : cmd.get_options()) {
    for (const std::string& l : o->get_lnames()) opts.names.push_back("--" + l);
    for (const std::string& s : o->get_snames()) opts.names.push_back("-" + s);
  }
  bool value_next = false;
  for (std::size_t i = from; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--") break;
    if (value_next) {
      value_next = false;
      continue;
    }
    if (a.size() < 2 || a[0] != '-' || looks_like_number(a)) continue;
    bool is_long = a[1] == '-';
    std::string name = is_long ? a.substr(0, a.find('=')) : a.substr(0, 2);
    const CLI::Option* o = opts.find(cmd, name);
    if (!o)
      return fmt::format("norm: error: unknown option `{}` for `{}`{}\n(`norm help {}` lists its options)\n", name,
                         path, did_you_mean(name, opts.names), path.substr(5));
    bool attached = is_long ? a.find('=') != std::string::npos : a.size() > 2;
    value_next = o->get_expected_min() > 0 && !attached;
  }
  return "";
}

}  // namespace

std::string check_warning_flag(const std::string& flag) {
  std::string w = flag.substr(2);
  if (w.empty())
    return "norm: error: `-W` needs a code: -Werror, -Werror=CODE, -Wno-CODE, -Wnote=CODE or -WCODE (`norm check` "
           "lists the code of every diagnostic in brackets)\n";
  if (w == "error") return "";
  std::string prefix, code = w;
  for (const char* p : {"error=", "no-", "note="})
    if (w.rfind(p, 0) == 0) prefix = p, code = w.substr(std::string(p).size());
  const CodeInfo* c = find_code(code);
  if (c && c->severity != Severity::Error) return "";
  if (c)
    return fmt::format("norm: error: `{}`: `{}` is an error, and errors cannot be silenced or changed\n", flag, code);
  std::vector<std::string> forms = {"-Werror"};
  for (const std::string& k : adjustable_codes()) forms.push_back("-W" + prefix + k);
  return fmt::format("norm: error: unknown warning option `{}`{}\n", flag, did_you_mean(flag, forms));
}

std::optional<int> front(const CLI::App& app, const std::vector<std::string>& args,
                         const std::vector<std::string>& warning_flags) {
  if (args.empty() && warning_flags.empty()) return print_commands(app), 0;
  if (!args.empty() && args[0] == "help") return help(app, args);
  if (args.empty()) {
    fmt::print(stderr, "norm: error: `{}` goes with a command: `norm check {} FILE...`\n", warning_flags[0],
               warning_flags[0]);
    return 2;
  }
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "--version") return std::nullopt;
  if (first[0] == '-') {
    fmt::print(stderr, "norm: error: unknown option `{}`{}; options go after the command (`norm help`)\n", first,
               did_you_mean(first, {"--help", "--version"}));
    return 2;
  }
  const CLI::App* cmd = find_command(app, first);
  if (!cmd) return unknown_command(app, first);
  std::string path = "norm " + first;
  std::size_t from = 1;
  if (args.size() > 1) {
    if (const CLI::App* sub = find_command(*cmd, args[1])) {
      cmd = sub, path += " " + args[1], from = 2;
    } else if (args[1][0] != '-' && takes_only_commands(*cmd)) {  // `norm export sor`
      fmt::print(stderr, "norm: error: `norm {}` has no command `{}`{}\n", first, args[1],
                 did_you_mean(args[1], command_names(*cmd)));
      return 2;
    }
  }
  if (!warning_flags.empty() && first != "check") {
    fmt::print(stderr, "norm: error: `{}`: `{}` prints no compiler diagnostics; the -W flags go with `norm check`\n",
               warning_flags[0], path);
    return 2;
  }
  for (const std::string& f : warning_flags)
    if (std::string e = check_warning_flag(f); !e.empty()) return fmt::print(stderr, "{}", e), 2;
  if (std::string e = check_options(*cmd, path, args, from); !e.empty()) return fmt::print(stderr, "{}", e), 2;
  return std::nullopt;
}

int parse_error(const CLI::App& app, const std::vector<std::string>& args, const CLI::ParseError& e) {
  const CLI::App* cmd = args.empty() ? nullptr : find_command(app, args[0]);
  std::string path = cmd ? "norm " + args[0] : "norm";
  if (cmd && args.size() > 1)
    if (const CLI::App* sub = find_command(*cmd, args[1])) cmd = sub, path += " " + args[1];
  if (cmd && dynamic_cast<const CLI::RequiredError*>(&e))
    for (const CLI::Option* o : cmd->get_options())
      if (o->get_required() && o->count() == 0) {
        fmt::print(stderr, "norm: error: `{}` needs {}: {} (`norm help {}`)\n", path, o->get_name(),
                   o->get_description(), path.substr(5));
        return 2;
      }
  std::string what = e.what();
  if (!what.empty()) what[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(what[0])));
  fmt::print(stderr, "norm: error: {}: {}\n", path, what);
  return 2;
}

}  // namespace norm::cli
