#include "tools/norm/paths.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace norm::cli {

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec) && !ec;
  fs::path pa = fs::weakly_canonical(fs::absolute(a, ec), ec), pb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return pa == pb;
}

std::string refuse_overwrite(const std::string& out, const std::string& option,
                             const std::vector<std::string>& inputs) {
  if (out.empty()) return {};
  for (const std::string& in : inputs)
    if (!in.empty() && same_file(out, in))
      return fmt::format("norm: error: {} `{}` is also an input (`{}`): refusing to overwrite it\n", option, out, in);
  return {};
}

std::string safe_file_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
              (c == '.' && !out.empty());
    out += ok ? c : '_';
    if (out.size() >= 100) break;
  }
  return out.empty() ? "_" : out;
}

}  // namespace norm::cli

namespace norm::cli {

std::string write_atomically(const std::string& path, const std::string& text) {
  // A device or a pipe (`-o /dev/null`, `-o /dev/stdout`) is written to as it
  // is: renaming a file over it would replace the device with that file.
  std::error_code st_ec;
  std::filesystem::file_status st = std::filesystem::status(path, st_ec);
  if (!st_ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    if (std::filesystem::is_directory(st)) return fmt::format("cannot write `{}`: it is a directory", path);
    errno = 0;
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.flush();
    if (!out) return fmt::format("cannot write `{}`: {}", path, errno ? std::strerror(errno) : "the write failed");
    return {};
  }
  std::string tmp = path + ".tmp";
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    int open_errno = errno;
    out << text;
    out.flush();
    if (!out) {
      int e = open_errno ? open_errno : errno;
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return fmt::format("cannot write `{}`: {}", path, e ? std::strerror(e) : "the write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return fmt::format("cannot rename `{}` to `{}`: {}", tmp, path, ec.message());
  return {};
}

}  // namespace norm::cli
