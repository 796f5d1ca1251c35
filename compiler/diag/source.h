// Source files and locations. Diagnostics point into files by FileId, so a
// location is a small value type that can be copied into the AST freely.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace norm {

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = 0xffffffffu;

// A source range: 1-based line and column (columns count code points), and
// the length of the range in code points on that line. line == 0: no place.
struct Loc {
  FileId file = kNoFile;
  std::uint32_t line = 0;
  std::uint32_t col = 0;
  std::uint32_t len = 0;

  bool known() const { return file != kNoFile && line != 0; }
  friend bool operator==(const Loc&, const Loc&) = default;
};

// Owns the text of every file loaded in one compilation.
class SourceManager {
 public:
  // Adds a file with its contents; `path` is what diagnostics print.
  FileId add(std::string path, std::string text);
  const std::string& path(FileId id) const { return files_[id].path; }
  const std::string& text(FileId id) const { return files_[id].text; }
  std::size_t size() const { return files_.size(); }
  // The text of a 1-based line, without its line break ("" past the end).
  std::string_view line(FileId id, std::uint32_t line) const;

 private:
  struct File {
    std::string path;
    std::string text;
    std::vector<std::uint32_t> line_starts;  // byte offsets
  };
  std::vector<File> files_;
};

}  // namespace norm
