// The real-time loop and the watchdog, on real threads and the real clock.

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "haptics/realtime_loop.h"
#include "haptics/watchdog.h"

namespace hb::haptics {
namespace {

#if defined(__SANITIZE_THREAD__)
// TSAN slows code 5-15x: timing is measured and reported, not asserted
constexpr bool kTimingAsserted = false;
constexpr std::int64_t kLongRunTicks = 1'000;
#else
constexpr bool kTimingAsserted = true;
constexpr std::int64_t kLongRunTicks = 5'000;
#endif

constexpr std::int64_t kMs = 1'000'000;
// a servo tick's work: the negotiation step and a Box2D step take a few us
constexpr std::int64_t kWorkload_ns = 5'000;
// On time: the 200 us, within one period: 1 ms. The shares of ticks
// within them are printed, not asserted: this 2-core VM stalls even a
// SCHED_FIFO thread on an idle core (docs/performance.md: the empty-tick floor
// gave p99 464 us; one fresh-clone CI run had 89.9% within 200 us and 6.3%
// overruns), so they are the benchmark's (bench_realtime) to measure. The
// median start of at most 20 us is what tells a good loop from a bad one
// whatever the stalls: a loop that sleeps without spinning does not reach it
// (64 us measured here with spin_ns = 0).
constexpr std::int64_t kOnTimeBound_ns = 200'000;
constexpr std::int64_t kWithinPeriod_ns = 1'000'000;
constexpr double kMedianBound_us = 20.0;
// a fixed grid whose ticks all start on time gives 1; stalls that make 10% of
// the starts late by anything still leave 0.8; a wandering phase gives near 0
constexpr double kGridCoherence = 0.5;
// without SCHED_FIFO (no CAP_SYS_NICE) a CFS thread competes with the build
// for the core; only a weak bound holds there
constexpr double kMedianBoundNoFifo_us = 100.0;

// burns `ns` of wall time doing arithmetic, like a servo step would
double busy_work(std::int64_t ns) {
  const std::int64_t until = monotonic_now_ns() + ns;
  double x = 1.0;
  while (monotonic_now_ns() < until) x = x * 1.0000001 + 1e-9;
  return x;
}

// How well the tick starts keep one phase of the period: the length of the
// mean of the unit vectors at angle 2 pi ((start - first start) mod period) /
// period. Near 1 on a fixed grid, whatever the stalls and skipped deadlines
// (whole periods); near 0 when the phase wanders, as it does on relative
// deadlines that drift by each tick's run time.
double grid_coherence(const std::vector<std::int64_t>& starts, std::int64_t period_ns) {
  double c = 0.0;
  double s = 0.0;
  for (const std::int64_t t : starts) {
    const double a = 2.0 * std::numbers::pi *
                     static_cast<double>((t - starts.front()) % period_ns) /
                     static_cast<double>(period_ns);
    c += std::cos(a);
    s += std::sin(a);
  }
  return std::hypot(c, s) / static_cast<double>(starts.size());
}

// the median of start - tick * period over ticks [from, to): where the grid
// lies, unmoved by a stall that delays a few ticks
std::int64_t grid_offset(const std::vector<std::int64_t>& starts, std::size_t from, std::size_t to,
                         std::int64_t period_ns) {
  std::vector<std::int64_t> offsets;
  for (std::size_t i = from; i < to; ++i) {
    offsets.push_back(starts[i] - static_cast<std::int64_t>(i) * period_ns);
  }
  const std::size_t mid = offsets.size() / 2;
  std::nth_element(offsets.begin(), offsets.begin() + static_cast<std::ptrdiff_t>(mid),
                   offsets.end());
  return offsets[mid];
}

RealtimeParams test_params(std::int64_t ticks) {
  RealtimeParams p;
  p.max_ticks = ticks;
  // not pinned: ctest runs tests in parallel, and the kernel places FIFO
  // threads on whichever core is free
  p.scheduling.cpu = kNoCpu;
  p.print_warning = false;
  return p;
}

// the tests that stall a tick on purpose check logic, not timing: a SCHED_FIFO
// thread spinning for tens of ms would hold a core from the timing test that
// ctest runs beside them
RealtimeParams stalling_params(std::int64_t ticks) {
  RealtimeParams p = test_params(ticks);
  p.scheduling.fifo_priority = 0;
  return p;
}

TEST(RealtimeLoop, RunsFiveSecondsAtOneKilohertzWithTicksOnTime) {
  RealtimeParams p = test_params(kLongRunTicks);
  // pinned, as the servo runs: measured better than letting the kernel migrate it
  p.scheduling.cpu = kLastCpu;
  RealtimeLoop loop(p);
  std::int64_t calls = 0;
  std::int64_t out_of_sequence = 0;
  double sink = 0.0;
  std::vector<std::int64_t> starts(kLongRunTicks, 0);
  const SchedulingGranted granted = loop.start([&](std::int64_t tick) {
    starts[static_cast<std::size_t>(tick)] = monotonic_now_ns();
    out_of_sequence += tick == calls ? 0 : 1;
    ++calls;
    sink += busy_work(kWorkload_ns);
    return true;
  });
  loop.join();
  const TimingReport r = loop.report();
  std::printf("%s(sink %g)\n", format_report(r).c_str(), sink);

  // the report agrees with what the callable saw
  EXPECT_EQ(r.ticks, kLongRunTicks);
  EXPECT_EQ(calls, kLongRunTicks);
  EXPECT_EQ(out_of_sequence, 0);
  EXPECT_EQ(loop.ticks(), kLongRunTicks);
  std::int64_t histogram_total = 0;
  for (const std::int64_t c : r.jitter_histogram) histogram_total += c;
  EXPECT_EQ(histogram_total, r.ticks);
  EXPECT_EQ(r.overruns, loop.overruns());
  EXPECT_LE(r.overruns, r.late_starts + r.long_ticks + r.skipped_deadlines);
  EXPECT_LE(r.jitter_p50_us, r.jitter_p99_us);
  EXPECT_LE(r.jitter_p99_us, r.jitter_max_us);
  EXPECT_LE(r.period_error_p99_us, r.period_error_max_us);
  EXPECT_GE(r.run_mean_us, kWorkload_ns / 1000.0);
  EXPECT_EQ(r.scheduling.fifo, granted.fifo);
  // wall time: ticks - 1 periods from the first to the last deadline, plus the last run
  const double expected_s = static_cast<double>(kLongRunTicks - 1 + r.skipped_deadlines) * 1e-3;
  EXPECT_GE(r.elapsed_s, expected_s);
  const double coherence = grid_coherence(starts, p.period_ns);
  std::printf("on time (200 us): %.2f%%, within one period: %.2f%%, grid coherence %.3f\n",
              100.0 * fraction_on_time(r, kOnTimeBound_ns),
              100.0 * fraction_on_time(r, kWithinPeriod_ns), coherence);
  if (!kTimingAsserted) return;
  // what a good loop shows and a stall of the machine cannot spoil: the fixed
  // grid (a loop on relative deadlines drifts by its tick's run time every
  // tick, 70 ms over this run, and its phase wanders) and the median start
  EXPECT_GT(coherence, kGridCoherence);
  EXPECT_LE(r.jitter_p50_us, granted.fifo ? kMedianBound_us : kMedianBoundNoFifo_us);
}

TEST(RealtimeLoop, LateTickRunsAtOnceAndTheGridStaysFixed) {
  constexpr std::int64_t kTicks = 300;
  // SCHED_FIFO kept: the 3 ms stall is short, and the grid check needs good timing
  RealtimeParams p = test_params(kTicks);
  // the machine's own stalls (27 ms seen under TSAN with ctest -j2) are caught up
  // too, so that only a loop that moved its grid could skip a deadline here
  p.max_lag_periods = 1'000;
  RealtimeLoop loop(p);
  std::vector<std::int64_t> starts(kTicks, 0);
  loop.start([&](std::int64_t tick) {
    starts[static_cast<std::size_t>(tick)] = monotonic_now_ns();
    if (tick == 100) busy_work(3 * kMs);
    busy_work(kWorkload_ns);
    return true;
  });
  loop.join();
  const TimingReport r = loop.report();
  std::printf("%s", format_report(r).c_str());
  EXPECT_EQ(r.ticks, kTicks);
  // within the lag bound nothing is skipped: the late ticks catch up
  EXPECT_EQ(r.skipped_deadlines, 0);
  EXPECT_GE(r.long_ticks, 1);
  // tick 101 starts about 2 ms late, tick 102 about 1 ms: both overruns
  EXPECT_GE(r.late_starts, 2);
  EXPECT_GE(r.overruns, 2);
  if (!kTimingAsserted) return;
  // the grid did not move: after the catch-up the ticks start where they did
  // before the stall (a loop that restarted its deadlines from the late tick
  // would be 3 ms further on)
  const std::int64_t before = grid_offset(starts, 0, 100, p.period_ns);
  const std::int64_t after = grid_offset(starts, 110, kTicks, p.period_ns);
  EXPECT_LT(std::abs(after - before), 200'000) << (after - before) / 1000 << " us";
}

TEST(RealtimeLoop, FarBehindItSkipsDeadlinesAndCountsThem) {
  constexpr std::int64_t kTicks = 200;
  RealtimeParams p = stalling_params(kTicks);
  p.max_lag_periods = 5;
  RealtimeLoop loop(p);
  std::int64_t calls = 0;
  loop.start([&](std::int64_t tick) {
    EXPECT_EQ(tick, calls);
    ++calls;
    if (tick == 50) busy_work(30 * kMs);
    return true;
  });
  loop.join();
  const TimingReport r = loop.report();
  std::printf("%s", format_report(r).c_str());
  // every simulated tick ran once; the wall-clock deadlines missed are counted
  EXPECT_EQ(calls, kTicks);
  EXPECT_EQ(r.ticks, kTicks);
  EXPECT_GE(r.catch_up_skips, 1);
  EXPECT_GE(r.skipped_deadlines, 25);
  EXPECT_GE(r.overruns, r.skipped_deadlines + 1);
  EXPECT_GE(r.elapsed_s, static_cast<double>(kTicks - 1 + r.skipped_deadlines) * 1e-3);
  EXPECT_LT(fraction_on_time(r, 100 * kMs), 1.0);
  if (!kTimingAsserted) return;
  // 30 ms stall: 30 deadlines passed, at most 5 of them caught up; room for
  // scheduling noise (this test runs without SCHED_FIFO, and a shared 2-core
  // VM here has been seen to stall a thread for several ms on its own)
  EXPECT_LE(r.skipped_deadlines, 80);
}

TEST(RealtimeLoop, CallableReturningFalseEndsTheRun) {
  RealtimeLoop loop(test_params(0));
  loop.start([](std::int64_t tick) { return tick < 9; });
  loop.join();
  EXPECT_TRUE(loop.finished());
  EXPECT_EQ(loop.report().ticks, 10);
}

TEST(RealtimeLoop, StopTokenEndsAnEndlessRun) {
  RealtimeLoop loop(test_params(0));
  loop.start([](std::int64_t) { return true; });
  while (loop.ticks() < 20) wait_until_ns(monotonic_now_ns() + kMs, 0);
  loop.stop();
  EXPECT_TRUE(loop.finished());
  const std::int64_t ticks = loop.report().ticks;
  EXPECT_GE(ticks, 20);
  EXPECT_EQ(ticks, loop.ticks());
}

TEST(RealtimeLoop, SaysWhatTheSchedulerDidNotGrant) {
  SchedulingRequest nothing;
  const SchedulingGranted plain = apply_scheduling(nothing);
  EXPECT_FALSE(plain.fifo);
  EXPECT_EQ(plain.cpu, kNoCpu);
  EXPECT_TRUE(plain.warning.empty());
  EXPECT_EQ(describe(plain), "SCHED_OTHER, any cpu");

  // a core that does not exist is refused, and the warning names it
  SchedulingGranted refused;
  std::jthread t([&] {
    SchedulingRequest r;
    r.cpu = 4000;
    r.thread_name = "hb-test";
    refused = apply_scheduling(r);
  });
  t.join();
  EXPECT_EQ(refused.cpu, kNoCpu);
  EXPECT_NE(refused.warning.find("cpu 4000"), std::string::npos) << refused.warning;
  EXPECT_NE(refused.warning.find("hb-test"), std::string::npos) << refused.warning;
}

cpu_set_t affinity_of_this_thread() {
  cpu_set_t set;
  CPU_ZERO(&set);
  EXPECT_EQ(pthread_getaffinity_np(pthread_self(), sizeof(set), &set), 0);
  return set;
}

int highest_cpu(const cpu_set_t& set) {
  for (int cpu = CPU_SETSIZE - 1; cpu >= 0; --cpu)
    if (CPU_ISSET(static_cast<std::size_t>(cpu), &set)) return cpu;
  return -1;
}

TEST(KeepOffCpu, LeavesEveryOtherCoreToTheThreadItsThreadsAndItsChildren) {
  const cpu_set_t mine = affinity_of_this_thread();
  if (CPU_COUNT(&mine) < 2) GTEST_SKIP() << "one core: nothing to keep off";
  int servo = -1;
  AffinityGranted g;
  cpu_set_t after{}, inherited{};
  std::string child;
  std::jthread t([&] {
    const cpu_set_t before = affinity_of_this_thread();
    servo = highest_cpu(before);
    g = keep_off_cpu(servo, "hb-test");
    after = affinity_of_this_thread();
    std::jthread([&] { inherited = affinity_of_this_thread(); }).join();
    // a process spawned from the thread (as ffmpeg is) inherits the mask too
    if (std::FILE* p = popen("grep Cpus_allowed_list /proc/self/status", "r")) {
      char line[256] = {};
      while (std::fgets(line, sizeof line, p) != nullptr) child += line;
      pclose(p);
    }
  });
  t.join();
  EXPECT_TRUE(g.narrowed);
  EXPECT_TRUE(g.warning.empty()) << g.warning;
  EXPECT_FALSE(CPU_ISSET(static_cast<std::size_t>(servo), &after));
  EXPECT_GE(CPU_COUNT(&after), 1);
  EXPECT_TRUE(CPU_EQUAL(&after, &inherited));
  // the list is the kernel's own format
  EXPECT_EQ(child, "Cpus_allowed_list:\t" + g.cpus + "\n");
}

TEST(KeepOffCpu, MovesThreadsThatChoseTheirOwnCores) {
  const cpu_set_t mine = affinity_of_this_thread();
  if (CPU_COUNT(&mine) < 2) GTEST_SKIP() << "one core: nothing to keep off";
  const int servo = highest_cpu(mine);
  std::atomic<int> step{0};
  cpu_set_t before{}, after{};
  // a thread that asks for every core, as Mesa's shader-cache thread does
  std::jthread stray([&] {
    EXPECT_EQ(pthread_setaffinity_np(pthread_self(), sizeof(mine), &mine), 0);
    before = affinity_of_this_thread();
    step.store(1);
    step.notify_all();
    step.wait(1);
    after = affinity_of_this_thread();
  });
  step.wait(0);
  // (this test's process is its own: ctest runs each test alone, so moving its
  // other threads too disturbs nothing)
  const ThreadsMoved m = move_threads_off_cpu(servo, "hb-test");
  step.store(2);
  step.notify_all();
  stray.join();
  EXPECT_TRUE(m.warning.empty()) << m.warning;
  EXPECT_GE(m.moved, 1);
  EXPECT_TRUE(CPU_ISSET(static_cast<std::size_t>(servo), &before));
  EXPECT_FALSE(CPU_ISSET(static_cast<std::size_t>(servo), &after));
  EXPECT_EQ(CPU_COUNT(&after), CPU_COUNT(&mine) - 1);
  // the calling thread is left alone
  const cpu_set_t caller = affinity_of_this_thread();
  EXPECT_TRUE(CPU_EQUAL(&mine, &caller));
}

TEST(KeepOffCpu, ChangesNothingWhenThatCoreIsTheOnlyOne) {
  AffinityGranted g;
  int only = -1;
  cpu_set_t after{};
  std::jthread t([&] {
    only = highest_cpu(affinity_of_this_thread());
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(static_cast<std::size_t>(only), &one);
    ASSERT_EQ(pthread_setaffinity_np(pthread_self(), sizeof(one), &one), 0);
    g = keep_off_cpu(only, "hb-test");
    after = affinity_of_this_thread();
  });
  t.join();
  EXPECT_FALSE(g.narrowed);
  EXPECT_TRUE(g.warning.empty()) << g.warning;
  EXPECT_EQ(g.cpus, std::to_string(only));
  EXPECT_EQ(CPU_COUNT(&after), 1);
  EXPECT_TRUE(CPU_ISSET(static_cast<std::size_t>(only), &after));
}

WatchdogParams test_watchdog() {
  WatchdogParams p;
  p.bound_ns = 20 * kMs;
  p.print_warning = false;
  return p;
}

TEST(Watchdog, FiresOnceWhenTheLoopStalls) {
  RealtimeLoop loop(stalling_params(400));
  std::atomic<int> zero_force_calls{0};
  Watchdog dog(loop.heartbeat(), test_watchdog(), [&] { zero_force_calls.fetch_add(1); });
  loop.start([](std::int64_t tick) {
    // the stall on purpose: 80 ms without a heartbeat
    if (tick == 100) busy_work(80 * kMs);
    return true;
  });
  dog.start();
  loop.join();
  dog.stop();
  EXPECT_TRUE(dog.fired());
  // the 80 ms stall fires it once; a stall of the machine itself may add one
  EXPECT_GE(dog.fires(), 1);
  EXPECT_LE(dog.fires(), 3);
  EXPECT_EQ(zero_force_calls.load(), dog.fires());
  EXPECT_GE(dog.longest_stall_ns(), 60 * kMs);
}

TEST(Watchdog, StaysQuietOnAHealthyLoop) {
  RealtimeLoop loop(test_params(1'000));
  std::atomic<int> zero_force_calls{0};
  // a bound well above the VM's own stalls (up to 100 ms seen here), so that
  // only a loop that really stops could trip it
  WatchdogParams quiet = test_watchdog();
  quiet.bound_ns = 300 * kMs;
  Watchdog dog(loop.heartbeat(), quiet, [&] { zero_force_calls.fetch_add(1); });
  loop.start([](std::int64_t) {
    busy_work(kWorkload_ns);
    return true;
  });
  dog.start();
  loop.join();
  dog.stop();
  EXPECT_FALSE(dog.fired());
  EXPECT_EQ(zero_force_calls.load(), 0);
  // the stall it saw is the machine's own (52 ms seen on this VM), below the bound
  EXPECT_LT(dog.longest_stall_ns(), quiet.bound_ns);
  if (kTimingAsserted) {
    EXPECT_LT(dog.longest_stall_ns(), 100 * kMs);
  }
}

}  // namespace
}  // namespace hb::haptics
