// XML documents as a tree of elements with their attributes and places,
// read with expat (Debian's libexpat): the declaration, comments, a
// DOCTYPE, character and entity references (`&amp;`) as XML defines them.
// Text content is not kept (pedsim files have none that matters). Bounded:
// at most InputLimits::kXmlElements elements, 32 levels deep; expat's own
// protection refuses entity expansion bombs.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace norm::sim {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attrs;  // in file order, references decoded
  std::vector<XmlElement> children;
  int line = 0, col = 0;  // 1-based: where the start tag begins
  const std::string* attr(const std::string& k) const {
    for (const auto& [a, v] : attrs)
      if (a == k) return &v;
    return nullptr;
  }
};

// Parses `text`; false with `error` and its 1-based line and column.
bool parse_xml(const std::string& text, XmlElement& root, std::string& error, int& line, int& col);

}  // namespace norm::sim
