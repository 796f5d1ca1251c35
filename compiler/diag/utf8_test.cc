#include "compiler/diag/utf8.h"

#include <doctest/doctest.h>

using norm::utf8_length;

TEST_CASE("strict UTF-8: valid code points and the forms the parser would throw on") {
  CHECK(utf8_length("a", 0) == 1);
  CHECK(utf8_length("\xc3\xa9", 0) == 2);          // é
  CHECK(utf8_length("\xe2\x82\xac", 0) == 3);      // €
  CHECK(utf8_length("\xf0\x9f\x98\x80", 0) == 4);  // an emoji
  CHECK(utf8_length("\xf4\x8f\xbf\xbf", 0) == 4);  // U+10FFFF
  CHECK(utf8_length("\xc0\xaf", 0) == 0);          // overlong '/'
  CHECK(utf8_length("\xe0\x80\xaf", 0) == 0);      // overlong, 3 bytes
  CHECK(utf8_length("\xed\xa0\x80", 0) == 0);      // a surrogate
  CHECK(utf8_length("\xf4\x90\x80\x80", 0) == 0);  // past U+10FFFF
  CHECK(utf8_length("\xf6\x8f\x8d\x98", 0) == 0);  // the fuzzer's find
  CHECK(utf8_length("\xc3", 0) == 0);              // truncated
  CHECK(utf8_length("\x80", 0) == 0);              // lone continuation
}
