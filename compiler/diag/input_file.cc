#include "compiler/diag/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace norm {
namespace {

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a pipe";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes, std::string& out) {
  out.clear();
  // O_NONBLOCK: opening a FIFO without a writer must not hang; it is refused below.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::string("cannot open it: ") + std::strerror(errno);
  struct stat st {};
  std::string error;
  if (::fstat(fd, &st) != 0) {
    error = std::string("cannot read it: ") + std::strerror(errno);
  } else if (!S_ISREG(st.st_mode)) {
    error = std::string("it is ") + kind_of(st.st_mode) + " (give a regular file)";
  } else if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    error = "it is " + std::to_string(st.st_size) + " bytes, over the limit of " + std::to_string(max_bytes);
  } else {
    out.resize(static_cast<std::size_t>(st.st_size));
    std::size_t got = 0;
    while (got < out.size()) {
      ssize_t n = ::read(fd, out.data() + got, out.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        error = std::string("cannot read it: ") + std::strerror(errno);
        break;
      }
      if (n == 0) break;  // shrank while reading
      got += static_cast<std::size_t>(n);
    }
    out.resize(got);
    // grew while reading: whatever is past the size it had is not read
  }
  ::close(fd);
  if (!error.empty()) out.clear();
  return error;
}

}  // namespace norm
