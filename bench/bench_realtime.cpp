// The real-time servo under load: a timing program, not a Google Benchmark
// (the figure of merit is the deadline error of a 1 kHz loop over a minute,
// not the mean time of a function). It runs the real servo step (negotiation,
// Box2D board, controller path) on a stylus that draws a circle, pushes every
// tick's sample into the log ring, and a writer thread formats them into a
// file, while a load thread keeps the other core busy. Every thread but the
// loop keeps off the loop's core, as in `hapticboard run --realtime`. Prints
// the timing report; docs/performance.md "Real-time servo" has the figures and
// the method.
//
// `--tick empty --load none` is the floor: the loop calls a tick that does
// nothing, on a core with nothing else of ours, so what it measures is what
// the machine (kernel, hypervisor, host) does to a do-nothing FIFO thread.
//
//   bench_realtime [--seconds 60] [--load memory|compress|none] [--tick servo|empty]
//                  [--cpu N|-1] [--priority 80|0] [--spin-us 80]
//                  [--out /tmp/bench_realtime.log]

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "game/app/device_io.h"
#include "game/servo.h"
#include "haptics/realtime_loop.h"
#include "haptics/spsc_ring.h"
#include "haptics/triple_buffer.h"
#include "haptics/watchdog.h"

namespace {

using hb::haptics::monotonic_now_ns;

struct Options {
  double seconds = 60.0;
  std::string load = "compress";
  // servo: the real servo step, ring push and snapshot; empty: nothing
  std::string tick = "servo";
  int cpu = hb::haptics::kLastCpu;
  int priority = 80;
  std::int64_t spin_us = 80;
  std::string out = "/tmp/bench_realtime.log";
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* v = argv[i + 1];
    if (key == "--seconds")
      o.seconds = std::atof(v);
    else if (key == "--load")
      o.load = v;
    else if (key == "--tick")
      o.tick = v;
    else if (key == "--cpu")
      o.cpu = std::atoi(v);
    else if (key == "--priority")
      o.priority = std::atoi(v);
    else if (key == "--spin-us")
      o.spin_us = std::atoll(v);
    else if (key == "--out")
      o.out = v;
    else {
      std::fprintf(stderr, "bench_realtime: unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  if (o.tick != "servo" && o.tick != "empty") {
    std::fprintf(stderr, "bench_realtime: --tick servo|empty, got %s\n", o.tick.c_str());
    std::exit(2);
  }
  return o;
}

// a hand drawing a 15 u circle every 4 s: the springs and the ball keep working
class CircleStylus final : public hb::haptics::Stylus {
 public:
  Eigen::Vector2d read_position_u(std::int64_t tick) noexcept override {
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(tick) / 4000.0;
    return {15.0 * std::cos(phase), 15.0 * std::sin(phase)};
  }
  void write_force_N(const Eigen::Vector3d& f) noexcept override { last_ = f; }

 private:
  Eigen::Vector3d last_{0.0, 0.0, 0.0};
};

// the other core's work: an LZ77-style match search over a 4 MiB buffer
// (compression, as a video encoder or the log compressor would run), or a
// stream through 64 MiB (memory bandwidth, what evicts the servo's cache)
void load_thread(const std::string& kind, const std::stop_token& stop, std::uint64_t& sink) {
  if (kind == "none") return;
  const std::size_t size = kind == "memory" ? (64u << 20) : (4u << 20);
  std::vector<std::uint8_t> data(size);
  std::uint32_t x = 12345;
  for (auto& b : data) {
    x = x * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>((x >> 24) & 0x3f);  // few symbols: matches exist
  }
  std::vector<std::uint32_t> table(1u << 16, 0);
  while (!stop.stop_requested()) {
    if (kind == "memory") {
      for (std::size_t i = 0; i < size; i += 64) sink += data[i]++;
      continue;
    }
    for (std::size_t i = 0; i + 4 < size && !stop.stop_requested(); ++i) {
      const std::uint32_t h = (data[i] | data[i + 1] << 8 | data[i + 2] << 16) * 2654435761u >> 16;
      const std::uint32_t candidate = table[h];
      table[h] = static_cast<std::uint32_t>(i);
      std::size_t len = 0;
      while (len < 64 && candidate + len < i && i + len < size &&
             data[candidate + len] == data[i + len])
        ++len;
      sink += len;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  // the writer and the watchdog inherit this; the load thread pins itself to core 0
  const hb::haptics::AffinityGranted others = hb::haptics::keep_off_cpu(o.cpu, "hb-others");
  if (!others.warning.empty()) std::fprintf(stderr, "%s\n", others.warning.c_str());
  hb::game::ServoParams params;
  params.model = hb::game::default_params(hb::game::GameVersion::kModified);
  hb::game::ServoState state(params);
  CircleStylus stylus;
  hb::haptics::SpscRing<hb::game::Sample> log_ring(1u << 14);
  hb::haptics::TripleBuffer<hb::game::Sample> snapshot;

  std::uint64_t load_sink = 0;
  std::jthread load([&](const std::stop_token& st) {
    // on the other core: the servo's core is the last one
    hb::haptics::SchedulingRequest other_core;
    other_core.cpu = 0;
    other_core.thread_name = "hb-load";
    hb::haptics::apply_scheduling(other_core);
    load_thread(o.load, st, load_sink);
  });
  // the log writer: pops and formats every sample, as the CSV log would
  std::FILE* log_file = std::fopen(o.out.c_str(), "w");
  if (log_file == nullptr) {
    std::perror(o.out.c_str());
    return 2;
  }
  std::jthread writer([&](const std::stop_token& st) {
    hb::game::Sample s;
    while (!st.stop_requested() || log_ring.size_approx() > 0) {
      if (!log_ring.try_pop(s)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      std::fprintf(log_file, "%.3f,%.6f,%.6f,%.6f,%.6f\n", s.t_s, s.hip_u.x(), s.hip_u.y(),
                   s.ball_u.x(), s.ball_u.y());
    }
  });

  hb::haptics::RealtimeParams rp;
  rp.max_ticks = std::llround(o.seconds * 1000.0);
  rp.scheduling.cpu = o.cpu;
  rp.scheduling.fifo_priority = o.priority;
  rp.scheduling.lock_memory = true;
  rp.spin_ns = o.spin_us * 1000;
  hb::haptics::RealtimeLoop loop(rp);
  std::atomic<int> watchdog_fired{0};
  hb::haptics::Watchdog dog(loop.heartbeat(), hb::haptics::WatchdogParams{},
                            [&] { watchdog_fired.fetch_add(1); });
  const bool empty_tick = o.tick == "empty";
  const auto granted = loop.start([&](std::int64_t) {
    if (empty_tick) return true;
    const hb::game::TickOutput out = hb::game::app::play_tick(params, state, {&stylus, nullptr});
    log_ring.push_or_drop(out.sample);
    snapshot.write(out.sample);
    return true;
  });
  dog.start();
  loop.join();
  dog.stop();
  writer.request_stop();
  writer.join();
  load.request_stop();
  load.join();
  std::fclose(log_file);

  const hb::haptics::TimingReport r = loop.report();
  std::printf("load %s, tick %s, spin %lld us, granted %s, other threads on cpus %s\n%s",
              o.load.c_str(), o.tick.c_str(), static_cast<long long>(o.spin_us),
              hb::haptics::describe(granted).c_str(), others.cpus.c_str(),
              hb::haptics::format_report(r).c_str());
  std::printf("  on time within 100 us: %.4f%%, within 200 us: %.4f%%\n",
              100.0 * hb::haptics::fraction_on_time(r, 100'000),
              100.0 * hb::haptics::fraction_on_time(r, 200'000));
  std::printf("  log samples dropped %llu of %llu; watchdog fired %d; load sink %llu\n",
              static_cast<unsigned long long>(log_ring.dropped()),
              static_cast<unsigned long long>(log_ring.pushed() + log_ring.dropped()),
              watchdog_fired.load(), static_cast<unsigned long long>(load_sink % 10));
  return 0;
}
