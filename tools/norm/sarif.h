// SARIF 2.1.0 output, so CI systems and editors show findings inline.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "compiler/diag/diagnostic.h"

namespace norm::cli {

class Sarif {
 public:
  void add(const DiagnosticBag& diags, const SourceManager& sm);
  std::string str() const;

 private:
  nlohmann::json results_ = nlohmann::json::array();
  std::vector<std::string> rules_;
};

}  // namespace norm::cli
