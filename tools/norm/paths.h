// Output paths that cannot harm the inputs: a command refuses to write over
// one of its own input files, and names taken from input data (a
// scenario's `name`) become safe file names inside the output folder.
#pragma once

#include <string>
#include <vector>

namespace norm::cli {

// Whether a and b name the same file (the same inode when both exist, else
// the same normalized absolute path).
bool same_file(const std::string& a, const std::string& b);

// "" when `out` is none of `inputs`; else the error ("norm: error: ...\n")
// naming the option that would have overwritten it.
std::string refuse_overwrite(const std::string& out, const std::string& option,
                             const std::vector<std::string>& inputs);

// `name` as one file-name component: letters, digits, '.', '-' and '_'
// kept, anything else (slashes included) replaced by '_', no leading dot,
// never empty, at most 100 bytes.
std::string safe_file_name(const std::string& name);

// Writes `text` to PATH.tmp and renames it to `path` in one step, so that
// `path` is the old file or the whole new one, never a part; "" or the error
// (with the system's reason). A path that is a device or a pipe
// (/dev/null, /dev/stdout) is written to directly.
std::string write_atomically(const std::string& path, const std::string& text);

}  // namespace norm::cli
