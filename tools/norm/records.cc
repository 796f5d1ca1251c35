#include "tools/norm/records.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "compiler/diag/printable.h"
#include "experiment/metrics.h"
#include "tools/norm/line_reader.h"

namespace norm::cli {
namespace {

bool read_provenance(const Json& v, exp::Provenance& p) {
  auto num = [&](const Json& o, const char* key, std::size_t& out) {
    for (const auto& [k, x] : o.members)
      if (k == key && x.kind == Json::Kind::Number && x.number >= 0 && x.number < 1e15 &&
          x.number == std::floor(x.number))
        return out = static_cast<std::size_t>(x.number), true;
    return false;
  };
  auto str = [&](const Json& o, const char* key, std::string& out) {
    for (const auto& [k, x] : o.members)
      if (k == key && x.kind == Json::Kind::String) return out = x.text, true;
    return false;
  };
  if (v.kind != Json::Kind::Object) return false;
  for (const auto& [k, x] : v.members) {
    if (x.kind != Json::Kind::Object) continue;
    if (k == "sweep" && !(num(x, "run", p.run) && num(x, "runs", p.runs) && num(x, "shard", p.shard) &&
                          num(x, "shards", p.shards) && str(x, "digest", p.sweep)))
      return false;
    if (k == "digests" && !(str(x, "build", p.build) && str(x, "norms", p.norms) && str(x, "scenario", p.scenario)))
      return false;
  }
  return p.sweep.empty() == p.build.empty();
}

// The metrics object: every metric the table knows, each a finite number.
// The object's keys are looked up once each (a hostile record may have
// many), so this is linear in the record.
std::string read_metrics(const Json& v, exp::Metrics& m) {
  const std::vector<exp::MetricInfo>& infos = exp::metric_infos();
  // norm writes the metrics in the table's order: then the k-th member is
  // the k-th metric; otherwise (a record from elsewhere) a hash lookup
  std::unordered_map<std::string_view, const Json*> by_key;
  auto find = [&](std::size_t k) -> const Json* {
    if (k < v.members.size() && v.members[k].first == infos[k].name) return &v.members[k].second;
    if (by_key.empty())
      for (const auto& [key, x] : v.members) by_key.emplace(key, &x);
    auto it = by_key.find(infos[k].name);
    return it == by_key.end() ? nullptr : it->second;
  };
  for (std::size_t k = 0; k < infos.size(); ++k) {
    const Json* x = find(k);
    if (!x || x->kind != Json::Kind::Number) return fmt::format("metric `{}` is missing or not a number", infos[k].name);
    if (!std::isfinite(x->number)) return fmt::format("metric `{}` is {}, not a finite number", infos[k].name, x->number);
    m.*infos[k].field = x->number;
  }
  return {};
}

}  // namespace

std::string record_from_json(const Json& j, exp::RunRecord& r) {
  if (j.kind != Json::Kind::Object) return "a run record is a JSON object";
  if (std::none_of(j.members.begin(), j.members.end(), [](const auto& m) { return m.first == "sweep"; }))
    return "the record has no digests (`sweep`, `digests`): it was written by an older norm, whose build, norm "
           "base and scenario cannot be checked, and whose metrics may differ; rerun it";
  bool metrics = false;
  for (const auto& [k, v] : j.members) {
    if (k == "scenario" && v.kind == Json::Kind::String)
      r.scenario = v.text;
    else if (k == "system" && v.kind == Json::Kind::String)
      r.system = v.text;
    else if (k == "norms" && v.kind == Json::Kind::String)
      r.norms = v.text;
    else if (k == "calibration" && v.kind == Json::Kind::String)
      r.calibration = v.text;
    else if (k == "nav_perception" && v.kind == Json::Kind::String)
      r.nav_perception = v.text;
    else if (k == "seed" && v.kind == Json::Kind::Number) {
      if (!(v.number >= 0 && v.number <= 9007199254740992.0) || v.number != std::floor(v.number))
        return fmt::format("`seed` must be a whole number from 0 to 2^53, not {}", v.number);
      r.seed = static_cast<std::uint64_t>(v.number);
    } else if ((k == "simulated" || k == "wall") && v.kind == Json::Kind::Number) {
      if (!std::isfinite(v.number)) return fmt::format("`{}` must be a finite number of seconds", k);
      (k == "simulated" ? r.simulated : r.wall) = v.number;
    } else if (k == "metrics" && v.kind == Json::Kind::Object) {
      metrics = true;
      if (std::string e = read_metrics(v, r.metrics); !e.empty()) return e;
    }
  }
  if (r.scenario.empty() || r.system.empty() || !metrics) return "a run record needs `scenario`, `system` and `metrics`";
  if (!read_provenance(j, r.from))
    return "`sweep` needs run, runs, shard, shards and digest, and `digests` build, norms and scenario";
  return {};
}

std::string read_records(const std::string& path, std::vector<exp::RunRecord>& out, const RecordLimits& limits,
                         std::size_t* torn_tail) {
  LineReader in;
  if (std::string e = in.open(path, limits.max_line_bytes); !e.empty()) return "norm: error: " + e + "\n";
  JsonLimits jl;
  jl.max_bytes = limits.max_line_bytes;
  std::string line;
  JsonLines json(jl);
  while (true) {
    LineReader::Next n = in.next(line);
    if (n == LineReader::Next::End) return {};
    if (n == LineReader::Next::Error) return "norm: error: " + in.error() + "\n";
    auto fail = [&](const std::string& why) {
      return fmt::format("{}:{}: error: {}\n", path, in.line_number(), printable(why, false));
    };
    if (n == LineReader::Next::TooLong)
      return fail(fmt::format("the line is over the limit of {} bytes for one record", limits.max_line_bytes));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (out.size() >= limits.max_records)
      return fail(fmt::format("more than the limit of {} records in one merge", limits.max_records));
    std::string err;
    exp::RunRecord r;
    if (!json.parse(line, err) || !(err = record_from_json(json.value(), r)).empty()) {
      if (torn_tail && in.unterminated()) return ++*torn_tail, std::string();
      return fail(err);
    }
    r.where = fmt::format("{}:{}", path, in.line_number());
    out.push_back(std::move(r));
  }
}

}  // namespace norm::cli
