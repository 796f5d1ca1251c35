// The files norm's defaults name (norms/social-speed.norm, the office
// scenarios, the Nav2 parameter file) from any working directory: where
// they are relative to the current directory, else in the data folders of
// this norm, in order:
//   $NORM_DATA_DIR                    (set by hand)
//   <folder of the binary>/../share/norm   (an installed norm)
//   the source tree it was built from (the build's own build/tools/norm/norm)
#pragma once

#include <string>
#include <vector>

namespace norm::cli {

// The data folders above, in order, whether they exist or not.
std::vector<std::string> data_dirs();

// `rel` as a path that exists: `rel` itself when it does, else the first
// data folder's `rel`. "" with `error` naming every place it looked.
std::string find_data(const std::string& rel, std::string& error);

}  // namespace norm::cli
