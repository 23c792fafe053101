// The cost of one servo step, with and without the CSV log, against the bare
// Box2D step of the same world; and a whole 60 s run with its log.
// Method and figures: docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "game/app/batch_runner.h"
#include "game/app/run_setup.h"
#include "haptics/scripted_stylus.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

// a hand that circles the board for 10 minutes, in position mode
haptics::StylusScript circling_hand() {
  haptics::StylusScript s{haptics::ScriptMode::kPosition, {}};
  for (int i = 0; i <= 6000; ++i) {
    const double t = i * 0.1;
    const double a = 2.0 * std::numbers::pi * t / 20.0;
    s.samples.push_back({t, {25.0 * std::cos(a), 25.0 * std::sin(a)}});
  }
  return s;
}

// the modified game under VHC: rules, pits, the role policy and the cues all
// run, as in a real session
ServoParams bench_params() {
  RunChoices c;
  c.game = GameVersion::kModified;
  c.condition = "VHC";
  return make_run_setup(c).params;
}

std::string temp_log(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

void BM_BareBox2DStep(benchmark::State& st) {
  const ServoParams sp = bench_params();
  const ModelParams& p = sp.model;
  physics::Board board(p.board);
  std::int64_t i = 0;
  for (auto _ : st) {
    // a force that keeps the ball moving about, as the springs would
    const double a = static_cast<double>(i++) * 1e-3;
    board.step({std::cos(a), std::sin(a)}, p.negotiation.dt_s);
    benchmark::DoNotOptimize(board.ball());
  }
}
BENCHMARK(BM_BareBox2DStep);

void BM_ServoStep(benchmark::State& st) {
  const ServoParams sp = bench_params();
  const ModelParams& p = sp.model;
  ServoState state(sp);
  haptics::ScriptedStylus stylus(circling_hand(), p.hand, p.negotiation.dt_s, {0, 0});
  for (auto _ : st) benchmark::DoNotOptimize(play_tick(sp, state, {&stylus, nullptr}));
}
BENCHMARK(BM_ServoStep);

void BM_ServoStepWithLog(benchmark::State& st) {
  const ServoParams sp = bench_params();
  const ModelParams& p = sp.model;
  ServoState state(sp);
  haptics::ScriptedStylus stylus(circling_hand(), p.hand, p.negotiation.dt_s, {0, 0});
  // never committed: the temporary file is removed when the log goes away
  CsvLog log(temp_log("hb_bench_step.csv"));
  for (auto _ : st) log.write(play_tick(sp, state, {&stylus, nullptr}).sample);
}
BENCHMARK(BM_ServoStepWithLog);

void BM_Run60sWithLog(benchmark::State& st) {
  const ServoParams sp = bench_params();
  const ModelParams& p = sp.model;
  for (auto _ : st) {
    ServoState state(sp);
    haptics::ScriptedStylus stylus(circling_hand(), p.hand, p.negotiation.dt_s, {0, 0});
    CsvLog log(temp_log("hb_bench_run.csv"));
    run_batch(sp, state, {&stylus, nullptr}, {60000, false}, {&log, nullptr});
    log.commit();
  }
  std::filesystem::remove(temp_log("hb_bench_run.csv"));
}
BENCHMARK(BM_Run60sWithLog)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hb::game

BENCHMARK_MAIN();
