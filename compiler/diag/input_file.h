// Reading a whole input file (a norm base, a scenario, a map, a table) in
// bounded memory: only a regular file is read (a directory, /dev/zero, a
// pipe or a disk device gets a clear error before the first byte), and a
// file over its limit is refused from its size, before anything is
// allocated for it.
#pragma once

#include <cstddef>
#include <string>

namespace norm {

// "" with the contents in `out`, or the reason, without the path:
// "cannot open it: No such file or directory", "it is a directory (give a
// regular file)", "it is 70000000 bytes, over the limit of 67108864".
std::string read_input_file(const std::string& path, std::size_t max_bytes, std::string& out);

}  // namespace norm
