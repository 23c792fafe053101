// The cost of one servo step, with and without the log (CSV, CSV.zst, HDF5),
// against the bare Box2D step of the same world; and a whole 60 s run with
// its log, and the log's size.
// Method and figures: docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include "game/app/batch_runner.h"
#include "game/app/log_h5.h"
#include "game/app/log_writer.h"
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

// one benchmark per log format (docs/log-format.md): the writer is chosen by
// the extension, as `--log PATH` chooses it. Ticks run in batches of one .h5
// chunk, so every repetition runs a whole number of chunks and the chunk
// compressed every kH5ChunkRows ticks is counted as often as it comes in a
// run (the .h5 writer keeps no chunk cache: nothing is left for after the
// loop); the other formats run the same batches
void servo_step_with_log(benchmark::State& st, const char* name) {
  const ServoParams sp = bench_params();
  const ModelParams& p = sp.model;
  ServoState state(sp);
  haptics::ScriptedStylus stylus(circling_hand(), p.hand, p.negotiation.dt_s, {0, 0});
  // never committed: the temporary file is removed when the log goes away
  const std::unique_ptr<LogWriter> log = open_log(temp_log(name), {});
  constexpr auto kBatch = static_cast<benchmark::IterationCount>(kH5ChunkRows);
  while (st.KeepRunningBatch(kBatch)) {
    for (benchmark::IterationCount i = 0; i < kBatch; ++i) {
      log->write(play_tick(sp, state, {&stylus, nullptr}).sample);
    }
  }
}

void BM_ServoStepWithLog(benchmark::State& st) {
  servo_step_with_log(st, "hb_bench_step.csv");
}
BENCHMARK(BM_ServoStepWithLog);

void BM_ServoStepWithLogZst(benchmark::State& st) {
  servo_step_with_log(st, "hb_bench_step.csv.zst");
}
BENCHMARK(BM_ServoStepWithLogZst);

void BM_ServoStepWithLogH5(benchmark::State& st) {
  servo_step_with_log(st, "hb_bench_step.h5");
}
BENCHMARK(BM_ServoStepWithLogH5);

// .delta.h5: the delta filter before the shuffle and deflate
void BM_ServoStepWithLogH5Delta(benchmark::State& st) {
  servo_step_with_log(st, "hb_bench_step.delta.h5");
}
BENCHMARK(BM_ServoStepWithLogH5Delta);

// a whole minute of simulated play with its log committed; the counter
// "log_bytes" is the file's size: the bytes per minute of each format
void run_60s_with_log(benchmark::State& st, const char* name) {
  const ServoParams sp = bench_params();
  const ModelParams& p = sp.model;
  const std::string path = temp_log(name);
  for (auto _ : st) {
    ServoState state(sp);
    haptics::ScriptedStylus stylus(circling_hand(), p.hand, p.negotiation.dt_s, {0, 0});
    const std::unique_ptr<LogWriter> log = open_log(path, {{"type", "run"}});
    run_batch(sp, state, {&stylus, nullptr}, {60000, false}, {log.get(), nullptr});
    log->commit();
  }
  st.counters["log_bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}

void BM_Run60sWithLog(benchmark::State& st) {
  run_60s_with_log(st, "hb_bench_run.csv");
}
BENCHMARK(BM_Run60sWithLog)->Unit(benchmark::kMillisecond);

void BM_Run60sWithLogZst(benchmark::State& st) {
  run_60s_with_log(st, "hb_bench_run.csv.zst");
}
BENCHMARK(BM_Run60sWithLogZst)->Unit(benchmark::kMillisecond);

void BM_Run60sWithLogH5(benchmark::State& st) {
  run_60s_with_log(st, "hb_bench_run.h5");
}
BENCHMARK(BM_Run60sWithLogH5)->Unit(benchmark::kMillisecond);

void BM_Run60sWithLogH5Delta(benchmark::State& st) {
  run_60s_with_log(st, "hb_bench_run.delta.h5");
}
BENCHMARK(BM_Run60sWithLogH5Delta)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hb::game

BENCHMARK_MAIN();
