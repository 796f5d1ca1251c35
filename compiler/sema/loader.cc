// Reads files, parses them, and follows imports depth-first, reporting
// missing modules and import cycles with the chain that closes them.
#include "compiler/sema/loader.h"

#include <cstring>
#include <cerrno>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "compiler/diag/suggest.h"
#include "compiler/sema/stdlib.h"

namespace norm::sema {
namespace {

namespace fs = std::filesystem;

struct Pending {
  std::string key;   // canonical path, or "std:" + module
  std::string shown; // path as printed
  Loc import_loc;    // the import that asked for it
};

class Loader {
 public:
  Loader(Context& cx, const CompileOptions& opts) : cx_(cx), opts_(opts) {}

  void load_root(const std::string& path, const std::string* text) {
    if (text) {
      visit(Pending{"mem:" + path, path, Loc{}}, fs::path(path).parent_path(), text);
    } else {
      std::error_code ec;
      fs::path canon = fs::weakly_canonical(path, ec);
      visit(Pending{ec ? path : canon.string(), path, Loc{}}, fs::path(path).parent_path(), nullptr);
    }
  }

 private:
  // Reads a file from disk with the size and kind checks; nullopt on error.
  std::optional<std::string> read(const std::string& path, const Loc& at) {
    std::error_code ec;
    fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) {
      cx_.diags.error("file-not-found", at,
                      fmt::format("cannot open `{}`: {}", path, ec ? ec.message() : "No such file or directory"));
      return std::nullopt;
    }
    if (fs::is_directory(st)) {
      cx_.diags.error("not-a-file", at, fmt::format("`{}` is a directory, not a .norm file", path));
      return std::nullopt;
    }
    if (!fs::is_regular_file(st)) {
      cx_.diags.error("not-a-file", at, fmt::format("`{}` is not a regular file", path));
      return std::nullopt;
    }
    std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > opts_.max_file_bytes) {
      cx_.diags.error("file-too-large", at,
                      fmt::format("`{}` is {:.1f} MiB; the limit is {:.1f} MiB", path,
                                  static_cast<double>(size) / (1 << 20),
                                  static_cast<double>(opts_.max_file_bytes) / (1 << 20)));
      return std::nullopt;
    }
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      cx_.diags.error("file-not-found", at,
                      fmt::format("cannot read `{}`: {}", path, errno ? std::strerror(errno) : "the read failed"));
      return std::nullopt;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  void visit(const Pending& m, const fs::path& dir, const std::string* text) {
    if (done_.count(m.key)) return;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i].key != m.key) continue;
      Diagnostic& d = cx_.diags.error(
          "import-cycle", m.import_loc,
          fmt::format("importing `{}` closes a cycle of imports", m.shown));
      for (std::size_t j = i + 1; j < stack_.size(); ++j)
        d.notes.push_back({stack_[j].import_loc, fmt::format("`{}` is imported here", stack_[j].shown)});
      return;
    }
    std::string contents;
    if (text) {
      contents = *text;
    } else if (m.key.rfind("std:", 0) == 0 && opts_.stdlib_dir.empty()) {
      for (const StdlibFile& f : stdlib_files())
        if ("std:" + f.module == m.key) contents = f.text;
    } else {
      auto r = read(m.shown, m.import_loc);
      if (!r) return;
      contents = std::move(*r);
    }
    if (contents.size() > opts_.max_file_bytes) {
      cx_.diags.error("file-too-large", m.import_loc,
                      fmt::format("`{}` is {:.1f} MiB; the limit is {:.1f} MiB", m.shown,
                                  static_cast<double>(contents.size()) / (1 << 20),
                                  static_cast<double>(opts_.max_file_bytes) / (1 << 20)));
      return;
    }
    FileId id = cx_.sm.add(m.shown, std::move(contents));
    std::optional<ast::File> file = parse_file(cx_.sm, id, cx_.diags, opts_.limits);
    if (!file) return;
    stack_.push_back(m);
    for (const ast::Decl& d : file->decls) {
      const ast::Import* imp = std::get_if<ast::Import>(&d);
      if (!imp) continue;
      if (auto next = resolve(*imp, dir)) {
        fs::path next_dir = next->key.rfind("std:", 0) == 0 ? fs::path{} : fs::path(next->shown).parent_path();
        visit(*next, next_dir, nullptr);
      }
    }
    stack_.pop_back();
    done_.insert(m.key);
    std::string name = file->module ? file->module->text : m.shown;
    cx_.modules.push_back(Module{name, m.shown, std::move(*file)});
  }

  std::optional<Pending> resolve(const ast::Import& imp, const fs::path& dir) {
    if (imp.is_path) {
      fs::path p = dir / imp.module;
      std::error_code ec;
      fs::path canon = fs::weakly_canonical(p, ec);
      return Pending{ec ? p.string() : canon.string(), p.lexically_normal().string(), imp.loc};
    }
    if (imp.module.rfind("std.", 0) == 0) {
      std::vector<std::string> names;
      for (const StdlibFile& f : stdlib_files()) names.push_back(f.module);
      if (!opts_.stdlib_dir.empty()) {
        std::string rel = imp.module;
        std::replace(rel.begin(), rel.end(), '.', '/');
        fs::path p = fs::path(opts_.stdlib_dir) / (rel + ".norm");
        if (fs::exists(p)) return Pending{"std:" + imp.module, p.string(), imp.loc};
      } else {
        for (const StdlibFile& f : stdlib_files())
          if (f.module == imp.module)
            return Pending{"std:" + imp.module, "<stdlib>/" + f.path, imp.loc};
      }
      cx_.diags.error("unknown-module", imp.loc,
                      fmt::format("no standard module `{}`{}", imp.module, did_you_mean(imp.module, names)));
      return std::nullopt;
    }
    std::string rel = imp.module;
    std::replace(rel.begin(), rel.end(), '.', '/');
    fs::path p = dir / (rel + ".norm");
    if (!fs::exists(p)) {
      cx_.diags.error("unknown-module", imp.loc,
                      fmt::format("no module `{}`: `{}` does not exist", imp.module, p.string()));
      return std::nullopt;
    }
    std::error_code ec;
    fs::path canon = fs::weakly_canonical(p, ec);
    return Pending{ec ? p.string() : canon.string(), p.lexically_normal().string(), imp.loc};
  }

  Context& cx_;
  const CompileOptions& opts_;
  std::vector<Pending> stack_;
  std::set<std::string> done_;
};

}  // namespace

void load_modules(Context& cx, const std::string& path, const std::string* text,
                  const CompileOptions& opts) {
  Loader(cx, opts).load_root(path, text);
}

}  // namespace norm::sema
