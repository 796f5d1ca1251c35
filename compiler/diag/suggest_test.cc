#include "compiler/diag/suggest.h"

#include <doctest/doctest.h>

using namespace norm;

TEST_CASE("edit distance counts insertions, deletions and substitutions") {
  CHECK(edit_distance("distance", "distance", 3) == 0);
  CHECK(edit_distance("distanse", "distance", 3) == 1);
  CHECK(edit_distance("topolgy", "topology", 3) == 1);
  CHECK(edit_distance("", "abc", 5) == 3);
  CHECK(edit_distance("kitten", "sitting", 5) == 3);
  // Past the limit the exact value does not matter, only that it is larger.
  CHECK(edit_distance("abcdefgh", "zyxwvuts", 2) == 3);
}

TEST_CASE("closest picks the nearest name within a third of the word") {
  std::vector<std::string> names = {"distance", "interaction", "target", "id"};
  CHECK(closest("distanse", names) == "distance");
  CHECK(closest("interacton", names) == "interaction");
  CHECK(closest("zzzzzz", names).empty());
  CHECK(closest("distance", names).empty());  // the word itself is no suggestion
  CHECK(did_you_mean("targt", names) == "; did you mean `target`?");
  CHECK(did_you_mean("speed", names).empty());
}
