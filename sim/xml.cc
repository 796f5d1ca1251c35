#include "sim/xml.h"

#include <expat.h>

#include <string>

#include "sim/limits.h"

namespace norm::sim {
namespace {

struct Builder {
  XML_Parser parser = nullptr;
  XmlElement* root = nullptr;
  std::vector<XmlElement*> open;  // the elements not closed yet, innermost last
  std::size_t elements = 0;
  std::string error;
  int line = 0, col = 0;
  bool started = false;

  void fail(std::string why) {
    if (!error.empty()) return;
    error = std::move(why);
    line = static_cast<int>(XML_GetCurrentLineNumber(parser));
    col = static_cast<int>(XML_GetCurrentColumnNumber(parser)) + 1;
    XML_StopParser(parser, XML_FALSE);
  }

  static void start(void* data, const XML_Char* name, const XML_Char** attrs) {
    auto* b = static_cast<Builder*>(data);
    if (!b->error.empty()) return;
    if (++b->elements > InputLimits::kXmlElements)
      return b->fail("more than the limit of " + std::to_string(InputLimits::kXmlElements) + " elements");
    if (b->open.size() >= 32) return b->fail("nested too deeply");
    XmlElement* e;
    if (!b->started) {
      b->started = true;
      e = b->root;
    } else {
      b->open.back()->children.emplace_back();
      e = &b->open.back()->children.back();
    }
    e->name = name;
    e->line = static_cast<int>(XML_GetCurrentLineNumber(b->parser));
    e->col = static_cast<int>(XML_GetCurrentColumnNumber(b->parser)) + 1;
    for (const XML_Char** a = attrs; a[0]; a += 2) e->attrs.emplace_back(a[0], a[1]);
    b->open.push_back(e);
  }

  static void end(void* data, const XML_Char*) {
    auto* b = static_cast<Builder*>(data);
    if (!b->open.empty()) b->open.pop_back();
  }
};

}  // namespace

bool parse_xml(const std::string& text, XmlElement& root, std::string& error, int& line, int& col) {
  root = XmlElement{};
  Builder b;
  b.root = &root;
  b.parser = XML_ParserCreate("UTF-8");
  if (!b.parser) {
    error = "out of memory";
    line = col = 1;
    return false;
  }
  XML_SetUserData(b.parser, &b);
  XML_SetElementHandler(b.parser, &Builder::start, &Builder::end);
  // The element pointers of `open` stay valid: children are appended only to
  // the innermost open element, whose own vector never moves meanwhile.
  XML_Status st = XML_Parse(b.parser, text.data(), static_cast<int>(text.size()), XML_TRUE);
  bool ok = st == XML_STATUS_OK && b.error.empty();
  if (!ok && b.error.empty()) {
    XML_Error code = XML_GetErrorCode(b.parser);
    b.line = static_cast<int>(XML_GetCurrentLineNumber(b.parser));
    b.col = static_cast<int>(XML_GetCurrentColumnNumber(b.parser)) + 1;
    const XmlElement* inner = b.open.empty() ? nullptr : b.open.back();
    if (code == XML_ERROR_NO_ELEMENTS && inner) b.error = "<" + inner->name + "> is not closed";
    else if (code == XML_ERROR_TAG_MISMATCH && inner)
      b.error = "this end tag does not close <" + inner->name + ">, opened at " + std::to_string(inner->line) + ":" +
                std::to_string(inner->col);
    else if (code == XML_ERROR_NO_ELEMENTS) b.error = "no element: the file is empty";
    else b.error = XML_ErrorString(code);
  }
  XML_ParserFree(b.parser);
  if (ok) return true;
  error = b.error;
  line = b.line, col = b.col;
  return false;
}

}  // namespace norm::sim
