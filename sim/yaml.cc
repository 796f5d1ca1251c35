#include "sim/yaml.h"

#include <yaml.h>

#include <memory>
#include <string_view>
#include <unordered_set>

#include "sim/limits.h"

namespace norm::sim {
namespace {

struct Parser {
  yaml_parser_t p;
  yaml_event_t ev;
  bool have = false;
  std::size_t nodes = 0;
  YamlError error;

  explicit Parser(const std::string& text) {
    yaml_parser_initialize(&p);
    yaml_parser_set_input_string(&p, reinterpret_cast<const unsigned char*>(text.data()), text.size());
  }
  ~Parser() {
    if (have) yaml_event_delete(&ev);
    yaml_parser_delete(&p);
  }
  bool fail(int line, int col, std::string msg) {
    error = {line, col, std::move(msg)};
    return false;
  }
  bool next() {
    if (have) yaml_event_delete(&ev);
    have = false;
    if (!yaml_parser_parse(&p, &ev)) {
      std::string msg = p.problem ? p.problem : "bad YAML";
      if (p.context) msg += std::string(" (") + p.context + ")";
      return fail(static_cast<int>(p.problem_mark.line) + 1, static_cast<int>(p.problem_mark.column) + 1, msg);
    }
    have = true;
    return true;
  }
  int line() const { return static_cast<int>(ev.start_mark.line) + 1; }
  int col() const { return static_cast<int>(ev.start_mark.column) + 1; }

  // Reads the node that starts at the current event.
  bool node(YamlNode& out, int depth) {
    if (depth > 64) return fail(line(), col(), "nested too deeply");
    if (++nodes > InputLimits::kYamlNodes)
      return fail(line(), col(), "more than the limit of " + std::to_string(InputLimits::kYamlNodes) + " YAML nodes");
    out.line = line();
    out.col = col();
    switch (ev.type) {
      case YAML_ALIAS_EVENT: return fail(line(), col(), "aliases are not supported");
      case YAML_SCALAR_EVENT:
        if (ev.data.scalar.anchor) return fail(line(), col(), "anchors are not supported");
        out.kind = YamlNode::Kind::Scalar;
        out.scalar.assign(reinterpret_cast<const char*>(ev.data.scalar.value), ev.data.scalar.length);
        out.quoted = ev.data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
                     ev.data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
        return true;
      case YAML_SEQUENCE_START_EVENT:
        out.kind = YamlNode::Kind::Sequence;
        while (true) {
          if (!next()) return false;
          if (ev.type == YAML_SEQUENCE_END_EVENT) return true;
          out.items.emplace_back();
          if (!node(out.items.back(), depth + 1)) return false;
        }
      case YAML_MAPPING_START_EVENT: {
        out.kind = YamlNode::Kind::Mapping;
        std::unordered_set<std::string> seen;  // a hash set: a mapping may have many keys
        while (true) {
          if (!next()) return false;
          if (ev.type == YAML_MAPPING_END_EVENT) return true;
          if (ev.type != YAML_SCALAR_EVENT) return fail(line(), col(), "a key must be a plain word");
          std::string key(reinterpret_cast<const char*>(ev.data.scalar.value), ev.data.scalar.length);
          if (!seen.insert(key).second) return fail(line(), col(), "`" + key + "` is given twice");
          out.key_marks.emplace_back(line(), col());
          if (!next()) return false;
          out.members.push_back(YamlMember{key, YamlNode{}});
          if (!node(out.members.back().second, depth + 1)) return false;
        }
      }
      default: return fail(line(), col(), "unexpected YAML event");
    }
  }
};

}  // namespace

bool parse_yaml(const std::string& text, YamlNode& root, YamlError& error) {
  root = YamlNode{};
  root.kind = YamlNode::Kind::Mapping;
  root.line = root.col = 1;
  Parser ps(text);
  // stream start, then a document start (or the stream end: empty)
  if (!ps.next() || !ps.next()) return error = ps.error, false;
  if (ps.ev.type == YAML_STREAM_END_EVENT) return true;
  if (!ps.next()) return error = ps.error, false;  // the root node's first event
  if (ps.ev.type == YAML_DOCUMENT_END_EVENT) return true;
  if (!ps.node(root, 0)) return error = ps.error, false;
  return true;
}

}  // namespace norm::sim
