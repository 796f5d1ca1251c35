// A YAML document as a tree of scalars, sequences and mappings, each with
// its line and column, read with libyaml. Enough for scenario files: no
// anchors, aliases or tags (refused with their location).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace norm::sim {

struct YamlMember;

struct YamlNode {
  enum class Kind { Scalar, Sequence, Mapping } kind = Kind::Scalar;
  std::string scalar;
  bool quoted = false;                                   // "..." or '...': never a number
  std::vector<YamlNode> items;                           // Sequence
  std::vector<YamlMember> members;                       // Mapping, in file order
  std::vector<std::pair<int, int>> key_marks;            // Mapping: line/col of each key
  int line = 0, col = 0;                                 // 1-based
};

// A key and its value (named like a pair's members, which it replaces:
// a pair cannot hold the node type before it is complete).
struct YamlMember {
  std::string first;
  YamlNode second;
};

struct YamlError {
  int line = 0, col = 0;  // 1-based
  std::string message;    // "did not find expected key (while parsing a block mapping)"
};
// Parses the first document; false with `error` on failure. An empty text
// is an empty mapping.
bool parse_yaml(const std::string& text, YamlNode& root, YamlError& error);

}  // namespace norm::sim
