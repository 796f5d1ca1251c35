// Lines of a facts or records file, read in bounded memory: a line longer
// than the limit is skipped (reported, never held whole), a read failure
// is an error with the OS's reason (not the end of the input), and only
// regular files, pipes, sockets, terminals and /dev/null are read
// (/dev/zero, a directory or a disk device are refused before the first
// byte).
#pragma once

#include <cstddef>
#include <string>

namespace norm::cli {

class LineReader {
 public:
  LineReader() = default;
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // `path`, or standard input for "-"; "" or the error ("`x`: is a directory").
  std::string open(const std::string& path, std::size_t max_line_bytes);

  enum class Next { Line, TooLong, End, Error };
  // The next line without its newline (a last line without one counts).
  // TooLong: the line was over the limit and has been skipped. Error:
  // `error()` says why.
  Next next(std::string& line);
  const std::string& error() const { return error_; }
  std::size_t line_number() const { return lineno_; }
  // Whether the last line returned had no newline after it (the end of a
  // file whose writer was killed mid-line, or one written without).
  bool unterminated() const { return unterminated_; }

 private:
  bool fill();

  int fd_ = -1;
  bool own_ = false, eof_ = false, unterminated_ = false;
  std::size_t max_ = 0, lineno_ = 0;
  std::string buf_;
  std::size_t at_ = 0;
  std::string path_, error_;
};

}  // namespace norm::cli
