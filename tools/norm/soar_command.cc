#include "tools/norm/soar_command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "compiler/diag/input_file.h"
#include "compiler/diag/render.h"
#include "compiler/soar/export.h"
#include "compiler/soar/import.h"
#include "compiler/soar/reader.h"
#include "tools/norm/norm_source.h"

namespace norm::cli {
namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

int print(const DiagnosticBag& diags, const SourceManager& sm) {
  bool color = isatty(fileno(stderr)) && std::getenv("NO_COLOR") == nullptr;
  for (const Diagnostic& d : diags.all()) fmt::print(stderr, "{}", render_text(d, sm, color));
  return diags.has_errors() ? 1 : 0;
}

bool write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    fmt::print(stderr, "norm: error: {}: cannot write it\n", path.string());
    return false;
  }
  return true;
}

bool is_module_path(const std::string& s) {
  return !s.empty() && s.find('/') == std::string::npos && !ends_with(s, ".norm");
}

// Reads and imports the Soar files; false when nothing could be imported.
bool import_files(const std::vector<std::string>& files, soar::ImportOptions& opts, SourceManager& sm,
                  DiagnosticBag& diags, soar::Imported& out) {
  std::vector<soar::SoarFile> read;
  for (const std::string& f : files) {
    std::string text;
    if (std::string why = read_input_file(f, opts.compile.max_file_bytes, text); !why.empty()) {
      diags.error("file-not-found", Loc{}, fmt::format("{}: {}", f, why));
      continue;
    }
    FileId id = sm.add(f, text);
    read.push_back({id, soar::read_soar(id, sm.text(id), diags)});
  }
  if (diags.has_errors() && read.empty()) return false;
  return soar::import_soar(read, opts, sm, out, diags);
}

}  // namespace

bool is_soar_file(const std::string& path) { return ends_with(path, ".soar"); }

int run_export_soar(const ExportArgs& args) {
  SourceManager sm;
  DiagnosticBag diags;
  CompileOptions opts;
  opts.stdlib_dir = args.stdlib_dir;
  if (std::string e = not_norm_source(args.file); !e.empty()) return fmt::print(stderr, "{}", e), 1;
  std::optional<Program> program = compile_arg(args.file, sm, diags, opts);
  if (!program) return print(diags, sm), 1;
  std::string name = is_stdin(args.file) ? "stdin" : fs::path(args.file).stem().string();
  soar::Export out;
  bool ok = soar::export_soar(*program, name, is_stdin(args.file) ? "<stdin>" : args.file, out, diags);
  print(diags, sm);
  if (!ok) return 1;
  if (args.out == "-") return fmt::print("{}", out.productions), 0;
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec) return fmt::print(stderr, "norm: error: {}: cannot make the folder: {}\n", args.out, ec.message()), 1;
  fs::path dir(args.out);
  if (!write_file(dir / (name + ".soar"), out.productions) || !write_file(dir / "schema.norm", out.schema) ||
      !write_file(dir / "README.md", out.readme))
    return 1;
  std::size_t rules = 0;
  for (std::size_t i = 0; (i = out.productions.find("\nsp {", i)) != std::string::npos; ++i) ++rules;
  fmt::print("{}: {} Soar productions for {} operators; {} and README.md beside it\n",
             (dir / (name + ".soar")).string(), rules, program->operators().size(), (dir / "schema.norm").string());
  return 0;
}

int run_import_soar(const ImportArgs& args) {
  SourceManager sm;
  DiagnosticBag diags;
  soar::ImportOptions opts;
  opts.compile.stdlib_dir = args.stdlib_dir;
  opts.schema = args.schema;
  bool to_stdout = args.out.empty() || args.out == "-";
  opts.name = !args.name.empty() ? args.name : to_stdout ? "imported" : fs::path(args.out).stem().string();
  if (!args.schema.empty() && !is_module_path(args.schema)) {
    // The output imports the schema by its path from the output's folder.
    fs::path base = to_stdout ? fs::current_path() : fs::absolute(args.out).parent_path();
    opts.schema_import = "\"" + fs::relative(fs::absolute(args.schema), base).generic_string() + "\"";
  }
  soar::Imported imported;
  bool ok = import_files(args.files, opts, sm, diags, imported);
  diags.sort();
  print(diags, sm);
  // As a compiler does: an error (a production Soar would not read) writes nothing.
  if (!ok || diags.has_errors()) return 1;
  if (to_stdout) fmt::print("{}", imported.text);
  else if (!write_file(args.out, imported.text)) return 1;
  // The result must be a norm base: check it as written.
  SourceManager sm2;
  DiagnosticBag diags2;
  std::string shown = to_stdout ? "<imported>" : args.out;
  std::optional<Program> program =
      to_stdout ? compile_source("<imported>", imported.text, sm2, diags2, opts.compile)
                : compile_file(args.out, sm2, diags2, opts.compile);
  if (!program) {
    print(diags2, sm2);
    return 1;
  }
  std::size_t left_out = imported.productions_read - imported.productions_translated;
  fmt::print(stderr, "{}: {} operators, {} preferences from {} Soar productions{}\n", shown,
             program->operators().size(), program->preferences.size(), imported.productions_read,
             left_out ? fmt::format(" ({} left out: see the warnings)", left_out) : "");
  return 0;
}

std::optional<Program> compile_soar(const std::vector<std::string>& files, const std::string& schema,
                                    SourceManager& sm, DiagnosticBag& diags, const CompileOptions& copts) {
  soar::ImportOptions opts;
  opts.compile = copts;
  opts.schema = schema;
  opts.name = fs::path(files.front()).stem().string();
  if (!schema.empty() && !is_module_path(schema))
    opts.schema_import = "\"" + fs::absolute(schema).generic_string() + "\"";
  soar::Imported imported;
  if (!import_files(files, opts, sm, diags, imported)) return std::nullopt;
  std::optional<Program> p = compile_source(files.front() + " (imported)", imported.text, sm, diags, copts);
  if (p) soar::relocate(*p, imported);
  return p;
}

}  // namespace norm::cli
