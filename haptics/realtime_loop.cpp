#include "haptics/realtime_loop.h"

#include <dirent.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

namespace hb::haptics {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr double kNsPerUs = 1000.0;
// the stack the loop touches before its first tick, so the first ticks do not
// page-fault (with lock_memory the pages then stay resident)
constexpr std::size_t kStackPrefault_bytes = 64 * 1024;

void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

timespec to_timespec(std::int64_t ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / kNsPerS);
  ts.tv_nsec = static_cast<long>(ns % kNsPerS);
  return ts;
}

int resolve_cpu(int cpu) noexcept {
  if (cpu != kLastCpu) return cpu;
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  return online > 0 ? static_cast<int>(online - 1) : 0;
}

void request_fifo(int priority, SchedulingGranted& g, std::string& refused) {
  sched_param sp{};
  sp.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  if (rc != 0) {
    refused += "SCHED_FIFO priority " + std::to_string(priority) + " (" + std::strerror(rc) + ")";
    return;
  }
  int policy = 0;
  sched_param got{};
  pthread_getschedparam(pthread_self(), &policy, &got);
  g.fifo = policy == SCHED_FIFO;
  g.priority = got.sched_priority;
}

void request_cpu(int cpu, SchedulingGranted& g, std::string& refused) {
  cpu_set_t set;
  CPU_ZERO(&set);
  const int rc = cpu >= 0 && cpu < CPU_SETSIZE ? 0 : EINVAL;
  if (rc == 0) CPU_SET(static_cast<std::size_t>(cpu), &set);
  const int set_rc = rc == 0 ? pthread_setaffinity_np(pthread_self(), sizeof(set), &set) : rc;
  if (set_rc != 0) {
    if (!refused.empty()) refused += ", ";
    refused += "cpu " + std::to_string(cpu) + " (" + std::strerror(set_rc) + ")";
    return;
  }
  g.cpu = cpu;
}

void request_memory_lock(SchedulingGranted& g, std::string& refused) {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    g.memory_locked = true;
    return;
  }
  if (!refused.empty()) refused += ", ";
  refused += std::string("mlockall (") + std::strerror(errno) + ")";
}

void prefault_stack() noexcept {
  unsigned char stack[kStackPrefault_bytes];
  std::memset(stack, 0, sizeof(stack));
  // the empty asm "uses" the array, so the compiler cannot drop the writes
  asm volatile("" : : "r"(stack) : "memory");
}

double us(std::int64_t ns) noexcept {
  return static_cast<double>(ns) / kNsPerUs;
}

}  // namespace

SchedulingGranted apply_scheduling(const SchedulingRequest& request) {
  SchedulingGranted g;
  std::string refused;
  pthread_setname_np(pthread_self(), request.thread_name);
  if (request.fifo_priority > 0) request_fifo(request.fifo_priority, g, refused);
  if (request.cpu != kNoCpu) request_cpu(resolve_cpu(request.cpu), g, refused);
  if (request.lock_memory) request_memory_lock(g, refused);
  if (!refused.empty()) {
    g.warning = std::string("hapticboard: ") + request.thread_name + ": not granted: " + refused +
                "; running " + describe(g);
  }
  return g;
}

std::string describe(const SchedulingGranted& g) {
  std::string s = g.fifo ? "SCHED_FIFO priority " + std::to_string(g.priority) : "SCHED_OTHER";
  s += g.cpu == kNoCpu ? ", any cpu" : ", cpu " + std::to_string(g.cpu);
  if (g.memory_locked) s += ", memory locked";
  return s;
}

namespace {

// "0-2,5": the format of /proc/PID/status Cpus_allowed_list and taskset -c
std::string cpu_list(const cpu_set_t& set) {
  std::string s;
  for (std::size_t cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &set)) continue;
    std::size_t last = cpu;
    while (last + 1 < CPU_SETSIZE && CPU_ISSET(last + 1, &set)) ++last;
    if (!s.empty()) s += ',';
    s += std::to_string(cpu);
    if (last > cpu) s += '-' + std::to_string(last);
    cpu = last;
  }
  return s;
}

}  // namespace

AffinityGranted keep_off_cpu(int cpu, const char* who) {
  AffinityGranted g;
  cpu = resolve_cpu(cpu);
  cpu_set_t set;
  CPU_ZERO(&set);
  int rc = pthread_getaffinity_np(pthread_self(), sizeof(set), &set);
  const bool narrow = rc == 0 && cpu >= 0 && cpu < CPU_SETSIZE &&
                      CPU_ISSET(static_cast<std::size_t>(cpu), &set) && CPU_COUNT(&set) > 1;
  if (narrow) {
    cpu_set_t others = set;
    CPU_CLR(static_cast<std::size_t>(cpu), &others);
    rc = pthread_setaffinity_np(pthread_self(), sizeof(others), &others);
    if (rc == 0) {
      g.narrowed = true;
      set = others;
    }
  }
  g.cpus = cpu_list(set);
  if (rc != 0) {
    g.warning = std::string("hapticboard: ") + who + ": not granted: cores other than " +
                std::to_string(cpu) + " (" + std::strerror(rc) + "); running on " +
                (g.cpus.empty() ? "any cpu" : "cpus " + g.cpus);
  }
  return g;
}

ThreadsMoved move_threads_off_cpu(int cpu, const char* who) {
  ThreadsMoved m;
  cpu = resolve_cpu(cpu);
  if (cpu < 0 || cpu >= CPU_SETSIZE) return m;
  const auto cpu_index = static_cast<std::size_t>(cpu);
  DIR* tasks = opendir("/proc/self/task");
  if (tasks == nullptr) {
    m.warning = std::string("hapticboard: ") + who + ": not granted: moving threads off cpu " +
                std::to_string(cpu) + " (/proc/self/task: " + std::strerror(errno) + ")";
    return m;
  }
  const pid_t self = gettid();
  while (const dirent* entry = readdir(tasks)) {
    const pid_t tid = static_cast<pid_t>(std::atol(entry->d_name));
    if (tid <= 0 || tid == self) continue;
    cpu_set_t set;
    CPU_ZERO(&set);
    // a thread that ended meanwhile (ESRCH) needs nothing
    if (sched_getaffinity(tid, sizeof(set), &set) != 0) continue;
    if (!CPU_ISSET(cpu_index, &set) || CPU_COUNT(&set) < 2) continue;
    CPU_CLR(cpu_index, &set);
    if (sched_setaffinity(tid, sizeof(set), &set) == 0) {
      ++m.moved;
    } else if (errno != ESRCH && m.warning.empty()) {
      m.warning = std::string("hapticboard: ") + who + ": not granted: thread " +
                  std::to_string(tid) + " off cpu " + std::to_string(cpu) + " (" +
                  std::strerror(errno) + "); it may share the servo's core";
    }
  }
  closedir(tasks);
  return m;
}

std::int64_t monotonic_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

void wait_until_ns(std::int64_t deadline_ns, std::int64_t spin_ns) noexcept {
  const std::int64_t wake_ns = deadline_ns - spin_ns;
  if (monotonic_now_ns() < wake_ns) {
    const timespec ts = to_timespec(wake_ns);
    // EINTR: a signal woke us early; sleep again to the same absolute time
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  }
  while (monotonic_now_ns() < deadline_ns) cpu_relax();
}

// everything the loop measures, preallocated before the first tick
struct RealtimeLoop::Stats {
  explicit Stats(const RealtimeParams& p)
      : bin_ns(p.histogram_bin_ns),
        jitter(static_cast<std::size_t>(p.histogram_bins), 0),
        period_error(static_cast<std::size_t>(p.histogram_bins), 0) {}

  void add(std::vector<std::int64_t>& h, std::int64_t v) const noexcept {
    const std::int64_t last = static_cast<std::int64_t>(h.size()) - 1;
    ++h[static_cast<std::size_t>(std::clamp<std::int64_t>(v / bin_ns, 0, last))];
  }

  // one tick's timing: plain integer updates into the preallocated arrays
  void record(std::int64_t tick, std::int64_t deadline, std::int64_t start, std::int64_t end,
              std::int64_t prev_start, const RealtimeParams& p) noexcept {
    const std::int64_t jitter_ns = start - deadline;
    const std::int64_t run = end - start;
    add(jitter, jitter_ns);
    jitter_sum += jitter_ns;
    jitter_max = std::max(jitter_max, jitter_ns);
    if (tick > 0) {
      const std::int64_t error = std::abs(start - prev_start - p.period_ns);
      add(period_error, error);
      period_sum += start - prev_start;
      ++periods;
      period_error_max = std::max(period_error_max, error);
    }
    run_sum += run;
    run_max = std::max(run_max, run);
    const bool is_late = jitter_ns > p.late_bound_ns;
    const bool too_long = run > p.period_ns;
    late += is_late ? 1 : 0;
    long_ticks += too_long ? 1 : 0;
    overrun_ticks += is_late || too_long ? 1 : 0;
    ++ticks;
    last_end = end;
  }

  // the deadline after `deadline` on the fixed grid; only when the tick ended
  // more than max_lag periods behind it are the missed deadlines skipped
  std::int64_t next_deadline(std::int64_t deadline, std::int64_t end,
                             const RealtimeParams& p) noexcept {
    const std::int64_t next = deadline + p.period_ns;
    const std::int64_t behind = end - next;
    if (behind <= p.max_lag_periods * p.period_ns) return next;
    const std::int64_t skip = behind / p.period_ns;
    skipped += skip;
    ++catch_up_skips;
    return next + skip * p.period_ns;
  }

  std::int64_t bin_ns;
  std::vector<std::int64_t> jitter;
  std::vector<std::int64_t> period_error;
  std::int64_t ticks = 0;
  std::int64_t skipped = 0;
  std::int64_t catch_up_skips = 0;
  std::int64_t late = 0;
  std::int64_t long_ticks = 0;
  std::int64_t overrun_ticks = 0;
  std::int64_t jitter_sum = 0;
  std::int64_t jitter_max = 0;
  std::int64_t period_sum = 0;
  std::int64_t periods = 0;
  std::int64_t period_error_max = 0;
  std::int64_t run_sum = 0;
  std::int64_t run_max = 0;
  std::int64_t first_deadline = 0;
  std::int64_t last_end = 0;
};

RealtimeLoop::RealtimeLoop(const RealtimeParams& params)
    : params_(params), stats_(std::make_unique<Stats>(params)) {
  assert(params.period_ns > 0 && params.spin_ns >= 0 && params.spin_ns < params.period_ns);
  assert(params.histogram_bin_ns > 0 && params.histogram_bins >= 2);
  assert(params.max_lag_periods >= 1);
}

RealtimeLoop::~RealtimeLoop() {
  stop();
}

SchedulingGranted RealtimeLoop::start(TickFn tick) {
  assert(!thread_.joinable() && "start() once");
  tick_ = std::move(tick);
  thread_ = std::jthread([this](const std::stop_token& st) { run(st); });
  scheduled_.wait(false, std::memory_order_acquire);
  if (params_.print_warning && !granted_.warning.empty()) {
    std::fprintf(stderr, "%s\n", granted_.warning.c_str());
  }
  return granted_;
}

void RealtimeLoop::request_stop() noexcept {
  thread_.request_stop();
}

void RealtimeLoop::join() {
  if (thread_.joinable()) thread_.join();
}

void RealtimeLoop::stop() {
  request_stop();
  join();
}

void RealtimeLoop::run(const std::stop_token& stop) {
  granted_ = apply_scheduling(params_.scheduling);
  prefault_stack();
  scheduled_.store(true, std::memory_order_release);
  scheduled_.notify_all();

  Stats& s = *stats_;
  std::int64_t deadline = monotonic_now_ns() + params_.period_ns;
  s.first_deadline = deadline;
  std::int64_t prev_start = 0;
  for (std::int64_t tick = 0; params_.max_ticks == 0 || tick < params_.max_ticks; ++tick) {
    if (stop.stop_requested()) break;
    wait_until_ns(deadline, params_.spin_ns);
    const std::int64_t start = monotonic_now_ns();
    const bool keep_going = tick_(tick);
    const std::int64_t end = monotonic_now_ns();
    heartbeat_.beat();
    s.record(tick, deadline, start, end, prev_start, params_);
    prev_start = start;
    deadline = s.next_deadline(deadline, end, params_);
    ticks_.store(s.ticks, std::memory_order_relaxed);
    overruns_.store(s.overrun_ticks + s.skipped, std::memory_order_relaxed);
    if (!keep_going) break;
  }
  finished_.store(true, std::memory_order_release);
}

namespace {

// the upper edge of the bin holding quantile q, never above the exact maximum
double quantile_us(const std::vector<std::int64_t>& h, std::int64_t bin_ns, double q,
                   std::int64_t max_ns) {
  std::int64_t n = 0;
  for (const std::int64_t c : h) n += c;
  if (n == 0) return 0.0;
  const auto target = static_cast<std::int64_t>(std::ceil(q * static_cast<double>(n)));
  std::int64_t seen = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    seen += h[i];
    if (seen >= target) {
      const std::int64_t edge = static_cast<std::int64_t>(i + 1) * bin_ns;
      return us(i + 1 == h.size() ? max_ns : std::min(edge, max_ns));
    }
  }
  return us(max_ns);
}

double mean_us(std::int64_t sum_ns, std::int64_t count) {
  return count > 0 ? us(sum_ns) / static_cast<double>(count) : 0.0;
}

}  // namespace

TimingReport RealtimeLoop::report() const {
  assert(!thread_.joinable() && "report() after join()");
  const Stats& s = *stats_;
  TimingReport r;
  r.period_ns = params_.period_ns;
  r.ticks = s.ticks;
  r.skipped_deadlines = s.skipped;
  r.catch_up_skips = s.catch_up_skips;
  r.late_starts = s.late;
  r.long_ticks = s.long_ticks;
  r.overruns = s.overrun_ticks + s.skipped;
  r.jitter_mean_us = mean_us(s.jitter_sum, s.ticks);
  r.jitter_p50_us = quantile_us(s.jitter, s.bin_ns, 0.50, s.jitter_max);
  r.jitter_p99_us = quantile_us(s.jitter, s.bin_ns, 0.99, s.jitter_max);
  r.jitter_max_us = us(s.jitter_max);
  r.period_mean_us = mean_us(s.period_sum, s.periods);
  r.period_error_p50_us = quantile_us(s.period_error, s.bin_ns, 0.50, s.period_error_max);
  r.period_error_p99_us = quantile_us(s.period_error, s.bin_ns, 0.99, s.period_error_max);
  r.period_error_max_us = us(s.period_error_max);
  r.run_mean_us = mean_us(s.run_sum, s.ticks);
  r.run_max_us = us(s.run_max);
  r.elapsed_s = s.ticks > 0 ? static_cast<double>(s.last_end - s.first_deadline) / 1e9 : 0.0;
  r.histogram_bin_ns = s.bin_ns;
  r.jitter_histogram = s.jitter;
  r.scheduling = granted_;
  return r;
}

double fraction_on_time(const TimingReport& r, std::int64_t bound_ns) {
  const std::int64_t deadlines = r.ticks + r.skipped_deadlines;
  if (deadlines == 0) return 0.0;
  // whole bins at or below the bound; a bound inside a bin is rounded down (conservative)
  const auto bins = std::min<std::int64_t>(
      bound_ns / r.histogram_bin_ns, static_cast<std::int64_t>(r.jitter_histogram.size()) - 1);
  std::int64_t on_time = 0;
  for (std::int64_t i = 0; i < bins; ++i)
    on_time += r.jitter_histogram[static_cast<std::size_t>(i)];
  return static_cast<double>(on_time) / static_cast<double>(deadlines);
}

std::string format_report(const TimingReport& r) {
  char buf[512];
  const std::int64_t deadlines = r.ticks + r.skipped_deadlines;
  const double overrun_pct =
      deadlines > 0 ? 100.0 * static_cast<double>(r.overruns) / static_cast<double>(deadlines)
                    : 0.0;
  std::snprintf(buf, sizeof(buf),
                "real-time: %lld ticks in %.3f s (%s)\n"
                "  period mean %.3f us, error p50 %.1f us p99 %.1f us max %.1f us\n"
                "  start jitter p50 %.1f us p99 %.1f us max %.1f us; tick run mean %.1f us max "
                "%.1f us\n"
                "  overruns %lld (%.3f%%): %lld late starts, %lld long ticks, %lld skipped "
                "deadlines in %lld catch-up skips\n",
                static_cast<long long>(r.ticks), r.elapsed_s, describe(r.scheduling).c_str(),
                r.period_mean_us, r.period_error_p50_us, r.period_error_p99_us,
                r.period_error_max_us, r.jitter_p50_us, r.jitter_p99_us, r.jitter_max_us,
                r.run_mean_us, r.run_max_us, static_cast<long long>(r.overruns), overrun_pct,
                static_cast<long long>(r.late_starts), static_cast<long long>(r.long_ticks),
                static_cast<long long>(r.skipped_deadlines),
                static_cast<long long>(r.catch_up_skips));
  return buf;
}

}  // namespace hb::haptics
