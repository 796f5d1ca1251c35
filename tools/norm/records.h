// Run records as JSON lines (`norm experiment` writes them, `merge` and
// `--resume` read them back): the reader's limits, one record from one
// parsed line, and a whole file read in bounded memory.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "experiment/table.h"
#include "tools/norm/json.h"

namespace norm::cli {

struct RecordLimits {
  std::size_t max_line_bytes = std::size_t{1} << 20;  // one record: 1 MiB (a real one is ~2 KB)
  std::size_t max_records = 200'000;                  // over every file of one merge
};

// One record from one parsed line; "" or the reason it is not a record.
// Every metric must be present and finite; `seed` a whole number up to 2^53.
std::string record_from_json(const Json& j, exp::RunRecord& r);

// Appends the records of `path` to `out` (each with `where` = "path:line");
// "" or the error, located ("results.jsonl:12: error: ..."). With
// `torn_tail`, a last line without a newline that is not a whole record
// (a sweep killed while writing it) is dropped and counted there instead.
std::string read_records(const std::string& path, std::vector<exp::RunRecord>& out, const RecordLimits& limits = {},
                         std::size_t* torn_tail = nullptr);

}  // namespace norm::cli
