#include "tools/norm/line_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace norm::cli {

LineReader::~LineReader() {
  if (own_ && fd_ >= 0) ::close(fd_);
}

std::string LineReader::open(const std::string& path, std::size_t max_line_bytes) {
  path_ = path, max_ = max_line_bytes;
  if (path == "-") {
    fd_ = 0;
  } else {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) return "cannot open `" + path + "`: " + std::strerror(errno);
    own_ = true;
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0) return "cannot read `" + path + "`: " + std::strerror(errno);
  // /dev/null is an empty input; other devices (/dev/zero, /dev/urandom) never end
  struct stat null {};
  bool is_null = S_ISCHR(st.st_mode) && ::stat("/dev/null", &null) == 0 && st.st_rdev == null.st_rdev;
  bool ok = S_ISREG(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode) || ::isatty(fd_) || is_null;
  if (!ok) {
    const char* what = S_ISDIR(st.st_mode) ? "a directory" : S_ISCHR(st.st_mode) ? "a character device"
                       : S_ISBLK(st.st_mode) ? "a block device" : "not a regular file";
    return "cannot read `" + (path == "-" ? std::string("standard input") : path) + "`: it is " + what +
           " (give a file, a pipe or a terminal)";
  }
  return {};
}

// More bytes into buf_; false at the end of the input or on an error.
bool LineReader::fill() {
  if (eof_) return false;
  if (at_ > 0) buf_.erase(0, at_), at_ = 0;
  char chunk[65536];
  while (true) {
    ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n > 0) return buf_.append(chunk, static_cast<std::size_t>(n)), true;
    if (n == 0) return eof_ = true, false;
    if (errno == EINTR) continue;
    error_ = "cannot read `" + path_ + "` after line " + std::to_string(lineno_) + ": " + std::strerror(errno);
    return eof_ = true, false;
  }
}

LineReader::Next LineReader::next(std::string& line) {
  if (!error_.empty()) return Next::Error;
  bool skipping = false;
  std::size_t scanned = at_;  // where to look for the newline next
  while (true) {
    std::size_t nl = buf_.find('\n', scanned);
    if (nl != std::string::npos) {
      ++lineno_;
      if (skipping) {
        at_ = nl + 1;
        return Next::TooLong;
      }
      line.assign(buf_, at_, nl - at_);
      at_ = nl + 1;
      if (line.size() > max_) return Next::TooLong;
      return Next::Line;
    }
    if (buf_.size() - at_ > max_) {  // over the limit: drop what is held, keep skipping
      skipping = true;
      buf_.clear(), at_ = 0;
    }
    std::size_t held = buf_.size() - at_;  // no newline in them; fill() moves them to the front
    if (!fill()) {
      if (!error_.empty()) return Next::Error;
      if (skipping) return ++lineno_, at_ = buf_.size(), Next::TooLong;
      if (at_ >= buf_.size()) return Next::End;
      ++lineno_;
      unterminated_ = true;
      line.assign(buf_, at_, std::string::npos);
      at_ = buf_.size();
      return line.size() > max_ ? Next::TooLong : Next::Line;
    }
    scanned = held;
  }
}

}  // namespace norm::cli
