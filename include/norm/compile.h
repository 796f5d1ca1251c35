// Compiling .norm source into a network for the runtime (links the
// compiler: library norm_rete). A robot that ships `.normc` files needs
// only norm/agent.h and the runtime library.
#pragma once

#include <string>

#include "norm/agent.h"

namespace norm::rt {

// nullptr, with every error rendered into `error` ("file:line:col: error: ..."),
// when the program does not check.
NetworkPtr compile_norm(const std::string& path, std::string& error);
NetworkPtr compile_norm_source(const std::string& name, const std::string& text, std::string& error);

}  // namespace norm::rt
