// A stable text form of the checked program (`norm check --dump=ast`), for
// people reading what the checker understood and for golden tests.
#pragma once

#include <string>

#include "compiler/sema/program.h"

namespace norm {

std::string dump_program(const Program& p);

}  // namespace norm
