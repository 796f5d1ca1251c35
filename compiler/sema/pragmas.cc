// `pragma warning CODE LEVEL`: a norm file sets the level of a warning for
// the whole program, as a C compiler's pragma does; -W flags still win.
#include <fmt/format.h>

#include <algorithm>

#include "compiler/diag/codes.h"
#include "compiler/diag/suggest.h"
#include "compiler/sema/context.h"

namespace norm::sema {

void apply_pragmas(Context& cx) {
  // The warnings (and notes) a program can get, front end and analysis.
  static const std::vector<std::string> codes = adjustable_codes();
  cx.each<ast::Pragma>([&](const ast::Pragma& pr) {
    if (pr.kind.text != "warning") {
      cx.diags.error("unknown-pragma", pr.kind.loc,
                     fmt::format("unknown pragma `{}` (the pragma is `pragma warning CODE LEVEL`){}",
                                 pr.kind.text, did_you_mean(pr.kind.text, {"warning"})));
      return;
    }
    if (std::find(codes.begin(), codes.end(), pr.code.text) == codes.end()) {
      cx.diags.error("unknown-pragma", pr.code.loc,
                     fmt::format("`{}` is not a warning code{}", pr.code.text,
                                 did_you_mean(pr.code.text, codes)));
      return;
    }
    const std::string& l = pr.level.text;
    std::optional<Severity> level;
    if (l == "error") level = Severity::Error;
    else if (l == "warning") level = Severity::Warning;
    else if (l == "note") level = Severity::Note;
    else if (l != "off") {
      cx.diags.error("unknown-pragma", pr.level.loc,
                     fmt::format("unknown level `{}` (off, note, warning or error){}", l,
                                 did_you_mean(l, {"off", "note", "warning", "error"})));
      return;
    }
    cx.diags.set_default(pr.code.text, level);
  });
}

}  // namespace norm::sema
