// A console reporter that remembers each benchmark's time, then prints
// ratios between benchmarks of the same run (the project measures speed as
// ratios against a baseline measured alongside, not as absolute times).
#pragma once

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace norm::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  struct Ratio {
    std::string num, den, label;
  };
  RatioReporter(std::string title, std::vector<Ratio> ratios, std::string footer = {})
      : title_(std::move(title)), ratios_(std::move(ratios)), footer_(std::move(footer)) {}

  // With --benchmark_repetitions, a benchmark's median stands for it (and
  // --benchmark_enable_random_interleaving spreads the repetitions of all
  // benchmarks over the run, so a machine whose speed drifts meets every
  // size alike).
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Aggregate) {
        if (!medians_.count(r.run_name.str())) times_[r.benchmark_name()] = r.GetAdjustedRealTime();
      } else if (r.aggregate_name == "median") {
        medians_.insert(r.run_name.str());
        times_[r.run_name.str()] = r.GetAdjustedRealTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    fmt::print("\n{}:\n", title_);
    for (const Ratio& r : ratios_)
      if (times_.count(r.num) && times_.count(r.den) && times_[r.den] > 0)
        fmt::print("  {:<28} / {:<28} = {:8.2f}x  {}\n", r.num, r.den, times_[r.num] / times_[r.den],
                   r.label);
    if (!footer_.empty()) fmt::print("  {}\n", footer_);
  }

 private:
  std::string title_;
  std::vector<Ratio> ratios_;
  std::string footer_;
  std::map<std::string, double> times_;
  std::set<std::string> medians_;
};

// Runs the registered benchmarks with a RatioReporter.
inline int run_with_ratios(int argc, char** argv, RatioReporter reporter) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace norm::bench
