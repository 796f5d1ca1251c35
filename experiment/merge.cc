#include "experiment/merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace norm::exp {
namespace {

std::string where(const RunRecord& r) { return r.where.empty() ? "a record" : r.where; }

// One line if `key` of the records takes more than one value: each value
// with the first record that has it and how many do.
template <class Key>
std::string differ(const std::vector<const RunRecord*>& records, Key key, const std::string& what,
                   const std::string& advice) {
  std::map<std::string, std::pair<const RunRecord*, std::size_t>> seen;
  std::vector<std::string> order;
  for (const RunRecord* r : records) {
    auto [it, fresh] = seen.try_emplace(key(*r), r, 0);
    if (fresh) order.push_back(it->first);
    ++it->second.second;
  }
  if (seen.size() < 2) return {};
  std::vector<std::string> parts;
  for (const std::string& k : order)
    parts.push_back(fmt::format("{} ({}{})", k, where(*seen[k].first),
                                seen[k].second > 1 ? fmt::format(" and {} more", seen[k].second - 1) : ""));
  return fmt::format("norm: error: the records come from {} {}: {}; {}\n", seen.size(), what,
                     fmt::join(parts, ", "), advice);
}

std::string run_name(const RunRecord& r) {
  return fmt::format("{} {} seed {}", r.scenario, r.system, r.seed);
}

// Which runs are there, by index; which shards lack some or all of theirs.
std::string completeness(const std::vector<RunRecord>& records) {
  const std::size_t runs = records[0].from.runs, shards = records[0].from.shards;
  std::vector<const RunRecord*> at(runs, nullptr);
  std::string out;
  for (const RunRecord& r : records) {
    if (r.from.run >= runs) {
      out += fmt::format("norm: error: {}: run {} of a sweep of {}\n", where(r), r.from.run, runs);
      continue;
    }
    if (const RunRecord* first = at[r.from.run])
      out += fmt::format("norm: error: run {} appears twice ({} and {})\n", run_name(r), where(*first), where(r));
    else
      at[r.from.run] = &r;
  }
  if (!out.empty()) return out;
  std::vector<std::size_t> missing;
  for (std::size_t k = 1; k <= shards; ++k) {
    std::size_t expected = 0, present = 0;
    for (std::size_t i = k - 1; i < runs; i += shards) ++expected, present += at[i] != nullptr;
    if (present == 0 && expected > 0) missing.push_back(k);
    else if (present < expected)
      out += fmt::format("norm: error: shard {} of {} is incomplete: {} of its {} runs\n", k, shards, present, expected);
  }
  if (!missing.empty()) {
    std::vector<std::string> files;
    for (std::size_t k : missing) files.push_back(fmt::format("results-{}-of-{}.jsonl", k, shards));
    out += fmt::format("norm: error: shard{} {} of {} {} missing ({})\n", missing.size() == 1 ? "" : "s",
                       fmt::join(missing, ", "), shards, missing.size() == 1 ? "is" : "are", fmt::join(files, ", "));
  }
  return out;
}

}  // namespace

std::string join_shards(std::vector<RunRecord>& records) {
  if (records.empty()) return "norm: error: no run records in the files\n";
  for (const RunRecord& r : records)
    if (!r.from.known())
      return fmt::format(
          "norm: error: {}: the record has no digests (`sweep`, `digests`): it was written by an older "
          "norm, whose build, norm base and scenario cannot be checked; rerun it\n",
          where(r));
  // pointers, not copies: a merge may join many records
  std::vector<const RunRecord*> all;
  all.reserve(records.size());
  for (const RunRecord& r : records) all.push_back(&r);
  std::string out;
  out += differ(all, [](const RunRecord& r) { return r.from.build; }, "builds of norm",
                "rerun every shard with one build");
  out += differ(all, [](const RunRecord& r) { return r.from.norms; }, "norm bases",
                "a sweep runs one norm base");
  std::map<std::string, std::vector<const RunRecord*>> by_scenario;
  for (const RunRecord* r : all) by_scenario[r->scenario].push_back(r);
  for (const auto& [name, rs] : by_scenario)
    out += differ(rs, [](const RunRecord& r) { return r.from.scenario; },
                  fmt::format("versions of scenario `{}`", name), "its files changed between the shards");
  out += differ(all, [](const RunRecord& r) { return fmt::format("{} runs", r.from.runs); },
                "sweeps of different sizes", "merge the shards of one sweep");
  out += differ(all, [](const RunRecord& r) { return fmt::format("{} shards", r.from.shards); },
                "ways of sharding", "run every shard with the same --shard K/N");
  if (!out.empty()) return out;
  out += differ(all, [](const RunRecord& r) { return r.from.sweep; }, "sweeps",
                "their scenarios, systems, seeds or options differ");
  if (!out.empty()) return out;
  if (std::string c = completeness(records); !c.empty()) return c;
  // into sweep order: the indices sorted, then each record moved once
  std::vector<std::size_t> order(records.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return records[a].from.run < records[b].from.run; });
  std::vector<RunRecord> sorted;
  sorted.reserve(records.size());
  for (std::size_t i : order) sorted.push_back(std::move(records[i]));
  records = std::move(sorted);
  return {};
}

}  // namespace norm::exp
