#include "tools/norm/data_dir.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace norm::cli {
namespace {

namespace fs = std::filesystem;

std::string executable_dir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

}  // namespace

std::vector<std::string> data_dirs() {
  std::vector<std::string> dirs;
  auto add = [&](const fs::path& p) {
    if (p.empty()) return;
    std::string s = p.lexically_normal().string();
    for (const std::string& d : dirs)
      if (d == s) return;
    dirs.push_back(s);
  };
  if (const char* env = std::getenv("NORM_DATA_DIR"); env && *env) add(env);
  if (std::string exe = executable_dir(); !exe.empty()) add(fs::path(exe) / ".." / "share" / "norm");
#if defined(NORM_SOURCE_DIR) && defined(NORM_BUILT_BINARY)
  // Only the binary the build made: a copy or an installed one must not
  // depend on the sources it was built from being still there.
  std::error_code ec;
  if (fs::equivalent(fs::path("/proc/self/exe"), fs::path(NORM_BUILT_BINARY), ec)) add(NORM_SOURCE_DIR);
#endif
  return dirs;
}

std::string find_data(const std::string& rel, std::string& error) {
  std::error_code ec;
  if (fs::exists(rel, ec)) return rel;
  std::vector<std::string> tried = {fs::absolute(rel, ec).string()};
  for (const std::string& d : data_dirs()) {
    fs::path p = fs::path(d) / rel;
    if (fs::exists(p, ec)) return p.string();
    tried.push_back(p.string());
  }
  error = fmt::format("norm: error: the default `{}` was not found; looked in:\n", rel);
  for (const std::string& t : tried) error += "  " + t + "\n";
  error += "  (set NORM_DATA_DIR to the folder that holds norms/ and examples/, or name the file)\n";
  return "";
}

}  // namespace norm::cli
