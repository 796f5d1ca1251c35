// What norm's command line does around CLI11's parser, as git and cargo do:
// the command list on a bare `norm`, `norm help [COMMAND]`, unknown
// commands and options refused with "did you mean" (exit 2), missing
// arguments named, and the -W flags checked against the table of codes.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace norm::cli {

// Before parsing: the help requests and the refusals. An exit code when the
// command line is handled here (help printed, or an error); nullopt when
// CLI11 should parse it. `warning_flags` are the -W arguments taken out of
// `args` before.
std::optional<int> front(const CLI::App& app, const std::vector<std::string>& args,
                         const std::vector<std::string>& warning_flags);

// A CLI11 parse error as norm's: "norm: error: ...", exit 2.
int parse_error(const CLI::App& app, const std::vector<std::string>& args, const CLI::ParseError& e);

// "" when `flag` (-Werror, -Werror=CODE, -Wno-CODE, -Wnote=CODE, -WCODE)
// names a code whose level can be set; else the error line.
std::string check_warning_flag(const std::string& flag);

}  // namespace norm::cli
