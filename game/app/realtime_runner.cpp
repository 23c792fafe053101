#include "game/app/realtime_runner.h"

#include <cstdio>
#include <memory>
#include <thread>

#include "game/app/interrupt.h"
#include "haptics/spsc_ring.h"
#include "haptics/watchdog.h"

namespace hb::game::app {
namespace {

// 16 s of ticks: far more slack than a frame or a disk hiccup needs
constexpr std::size_t kRingTicks = 1u << 14;
// the writer sleeps this long when the ring is empty
constexpr auto kWriterIdle = std::chrono::microseconds(500);
// how often the writer looks for threads on the servo's core: a second of
// ticks (a few system calls per thread each time, on the writer's core)
constexpr std::int64_t kSweepEveryTicks = 1000;

// Moves the threads that set their own cores after keep_off_servo_core off
// the servo's: Mesa's shader-cache threads ask for every core, and it starts
// more of them when the first frames compile their shaders. The first refusal
// is printed, once. One thread uses it at a time.
class StraySweeper {
 public:
  explicit StraySweeper(int cpu) : cpu_(cpu) {}
  void sweep() {
    const haptics::ThreadsMoved m = haptics::move_threads_off_cpu(cpu_, "hb-others");
    if (m.warning.empty() || warned_) return;
    std::fprintf(stderr, "%s\n", m.warning.c_str());
    warned_ = true;
  }

 private:
  int cpu_;
  bool warned_ = false;
};

using TickRing = haptics::SpscRing<TickOutput>;

// The writer thread: hands every tick the servo pushed, in order, to the
// consumer until the servo is done and the ring is empty; once a second it
// moves stray threads off the servo's core (only once the servo is pinned).
void write_ticks(TickRing& ring, TickConsumer& consumer, StraySweeper& sweeper,
                 const std::atomic<bool>& servo_done, const std::atomic<bool>& servo_pinned) {
  TickOutput out;
  std::int64_t tick = 0;
  for (;;) {
    if (ring.try_pop(out)) {
      consumer.consume(tick++, out);
      if (tick % kSweepEveryTicks == 0 && servo_pinned.load(std::memory_order_acquire)) {
        sweeper.sweep();
      }
    } else if (servo_done.load(std::memory_order_acquire)) {
      if (!ring.try_pop(out)) return;
      consumer.consume(tick++, out);
    } else {
      std::this_thread::sleep_for(kWriterIdle);
    }
  }
}

// One servo tick on the real-time thread: the step, its output into the ring
// (never waiting), and whether the run goes on; `end` says why it stops.
bool servo_tick(const ServoParams& params, ServoState& state, const DeviceIo& io,
                const DeviceHooks& device, TickRing& ring, std::atomic<RunEnd>& end) {
  if (*input_missing(io, state.tick) != '\0') {
    end.store(RunEnd::kFailure);
    return false;
  }
  const TickOutput out = play_tick(params, state, io);
  ring.push_or_drop(out);
  const bool finite = out.sample.roles.f_out_N.allFinite() && state.negotiation.bad_numbers == 0;
  if (out.finished) end.store(RunEnd::kTrials);
  if (interrupted()) end.store(RunEnd::kInterrupted);
  if (!finite || (device.timed_out && device.timed_out())) end.store(RunEnd::kFailure);
  return !out.finished && !interrupted() && end.load() != RunEnd::kFailure;
}

}  // namespace

std::string keep_off_servo_core() {
  // the core the servo loop of run_realtime asks for
  const haptics::AffinityGranted g =
      haptics::keep_off_cpu(haptics::RealtimeParams{}.scheduling.cpu, "hb-others");
  if (!g.warning.empty()) std::fprintf(stderr, "%s\n", g.warning.c_str());
  return g.cpus;
}

RunStats run_realtime(const ServoParams& params, ServoState& state, const DeviceIo& io,
                      const RunLimits& limits, const RunOutputs& outputs, const DeviceHooks& device,
                      RealtimeStats& rt) {
  RunStats stats;
  stats.end = limits.max_ticks_is_failure ? RunEnd::kMaxTime : RunEnd::kDuration;
  auto ring = std::make_unique<TickRing>(kRingTicks);
  std::atomic<bool> servo_done{false};
  std::atomic<RunEnd> end{stats.end};
  TickConsumer consumer(params, outputs, stats);
  haptics::RealtimeParams rp;
  rp.max_ticks = limits.max_ticks;
  // once before the servo's thread exists (it would be moved too), then by the
  // writer while the servo runs pinned (a thread pinned to one core is left alone)
  StraySweeper sweeper(rp.scheduling.cpu);
  sweeper.sweep();
  std::atomic<bool> servo_pinned{false};
  std::jthread writer(
      [&](std::stop_token) { write_ticks(*ring, consumer, sweeper, servo_done, servo_pinned); });
  haptics::RealtimeLoop loop(rp);
  rt.scheduling =
      loop.start([&](std::int64_t) { return servo_tick(params, state, io, device, *ring, end); });
  servo_pinned.store(rt.scheduling.cpu != haptics::kNoCpu, std::memory_order_release);
  // a stalled servo thread must not leave a stale force on the hand
  haptics::Watchdog watchdog(loop.heartbeat(), haptics::WatchdogParams{}, [&device] {
    if (device.hold_zero_force) device.hold_zero_force();
  });
  watchdog.start();
  loop.join();
  watchdog.stop();
  rt.watchdog_fires = watchdog.fires();
  servo_done.store(true, std::memory_order_release);
  writer.join();
  stats.end = end.load();
  if (stats.end == RunEnd::kFailure) {
    const char* missing = input_missing(io, state.tick);
    rt.reason = state.negotiation.bad_numbers > 0 ? "a NaN or Inf in the force"
                : *missing != '\0'                ? missing
                                                  : "the device stopped sending";
    consumer.note_failure(stats.last.t_s, rt.reason);
  }
  rt.timing = loop.report();
  rt.ring_dropped = ring->dropped();
  stats.bad_numbers = state.negotiation.bad_numbers;
  return stats;
}

}  // namespace hb::game::app
