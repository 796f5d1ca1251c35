// Input text shown in a message, safe for a terminal: control characters
// (C0, DEL and the C1 range U+0080-U+009F, which includes CSI) and bytes
// that are not UTF-8 become visible escapes, so an error that quotes a
// hostile file cannot move the cursor, retitle the window or hide text.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "compiler/diag/utf8.h"

namespace norm {

inline std::string printable(std::string_view s, bool keep_newlines = true) {
  std::string out;
  out.reserve(s.size());
  auto hex = [&](unsigned c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", c & 0xffu);
    out += buf;
  };
  for (std::size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && !(c == '\n' && keep_newlines)) || c == 0x7f) hex(c);
      else out += static_cast<char>(c);
      ++i;
      continue;
    }
    std::size_t n = utf8_length(s, i);
    if (n == 0) {
      hex(c);
      ++i;
    } else if (n == 2 && c == 0xc2 && static_cast<unsigned char>(s[i + 1]) < 0xa0) {  // U+0080-U+009F
      hex(c), hex(static_cast<unsigned char>(s[i + 1]));
      i += 2;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace norm
