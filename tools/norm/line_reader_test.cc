#include "tools/norm/line_reader.h"

#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

using norm::cli::LineReader;

namespace {

std::string temp_file(const std::string& name, const std::string& text) {
  std::string p = (std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()))).string();
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

}  // namespace

TEST_CASE("line reader: lines, an over-long line skipped, an unterminated last line") {
  std::string p = temp_file("norm-lines-", "one\n" + std::string(200000, 'x') + "\nthree\nfour");
  LineReader in;
  REQUIRE(in.open(p, 1000).empty());
  std::string line;
  CHECK(in.next(line) == LineReader::Next::Line);
  CHECK(line == "one");
  CHECK(in.next(line) == LineReader::Next::TooLong);
  CHECK(in.line_number() == 2);
  CHECK(in.next(line) == LineReader::Next::Line);
  CHECK(line == "three");
  CHECK_FALSE(in.unterminated());
  CHECK(in.next(line) == LineReader::Next::Line);
  CHECK(line == "four");
  CHECK(in.unterminated());
  CHECK(in.next(line) == LineReader::Next::End);
  std::filesystem::remove(p);
}

TEST_CASE("line reader: devices and directories are refused before reading") {
  LineReader a, b, c;
  CHECK(a.open("/dev/zero", 100) == "cannot read `/dev/zero`: it is a character device (give a file, a pipe or a terminal)");
  CHECK(b.open("/", 100) == "cannot read `/`: it is a directory (give a file, a pipe or a terminal)");
  CHECK(c.open("/no/such/file", 100) == "cannot open `/no/such/file`: No such file or directory");
  LineReader null;  // an empty input, not an endless device
  REQUIRE(null.open("/dev/null", 100).empty());
  std::string line;
  CHECK(null.next(line) == LineReader::Next::End);
}

TEST_CASE("line reader: a line over the limit at the end of the input is skipped too") {
  std::string p = temp_file("norm-lines-tail-", "ok\n" + std::string(5000, 'y'));
  LineReader in;
  REQUIRE(in.open(p, 100).empty());
  std::string line;
  CHECK(in.next(line) == LineReader::Next::Line);
  CHECK(in.next(line) == LineReader::Next::TooLong);
  CHECK(in.next(line) == LineReader::Next::End);
  std::filesystem::remove(p);
}
