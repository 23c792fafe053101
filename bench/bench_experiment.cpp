// Virtual experiments without logs or video (issue 12 §6): simulated seconds
// of play per wall-clock second, with 1 and 2 jobs, for exp2 participants.
// The goal of 30 participants (about 25 min of play each) in 60 s on two
// cores is 750 simulated seconds per wall second. docs/performance.md,
// "Experiments".
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "game/app/experiment_command.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

namespace fs = std::filesystem;

// the play the study simulated: the sum of its blocks' simulated_s
double simulated_seconds(const fs::path& dir) {
  double total = 0.0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 13 || name.compare(name.size() - 13, 13, ".summary.json") != 0) continue;
    total += nlohmann::json::parse(read_text_file(e.path().string())).value("simulated_s", 0.0);
  }
  return total;
}

void BM_Exp2Study(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const int subjects = static_cast<int>(state.range(1));
  double simulated_s = 0.0;
  for (auto _ : state) {
    const fs::path dir = fs::temp_directory_path() / ("hb_bench_exp2_" + std::to_string(jobs));
    fs::remove_all(dir);
    ExperimentOptions o;
    o.design = "exp2";
    o.subjects = std::to_string(subjects);
    o.jobs = std::to_string(jobs);
    o.out_dir = dir.string();
    if (do_experiment(o) != 0) state.SkipWithError("the experiment failed");
    state.PauseTiming();
    simulated_s = simulated_seconds(dir);
    fs::remove_all(dir);
    state.ResumeTiming();
  }
  state.counters["simulated_s"] = simulated_s;
  state.counters["simulated_s_per_s"] =
      benchmark::Counter(simulated_s, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Exp2Study)
    ->Args({1, 4})
    ->Args({2, 4})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace hb::game::app

BENCHMARK_MAIN();
