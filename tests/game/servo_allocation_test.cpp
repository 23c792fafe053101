// The 1 kHz step allocates nothing (CONVENTIONS.md, issue 11 §4): every
// malloc, calloc and realloc of this program, Box2D's and the standard
// library's included, is counted while the step runs. A program of its own,
// since it replaces the C allocator's entry points for everything in it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>

#include "game/app/device_io.h"
#include "game/app/run_setup.h"
#include "game/servo.h"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
}

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

// a breakpoint here (gdb) shows who allocated
[[gnu::noinline]] void counted_allocation() {
  g_allocations.fetch_add(1);
}

void count() {
  if (g_counting.load(std::memory_order_relaxed)) counted_allocation();
}

}  // namespace

// glibc lets a program replace these: the shared libraries' calls come here
extern "C" void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}

namespace hb::game {
namespace {

using namespace hb::game::app;

// the first ticks may still take what a run takes once (the player's first
// route); Box2D's first contacts are warmed by the board (physics/board.cpp)
constexpr int kWarmUpTicks = 100;
constexpr int kCountedTicks = 120000;

long allocations_in_play(GameVersion game, const char* condition, const char* persona) {
  RunChoices c;
  c.game = game;
  c.condition = condition;
  c.persona = persona;
  c.stylus = "simulated";
  c.trials = 5;
  const RunSetup setup = make_run_setup(c);
  const auto stylus = make_stylus(c, setup.params);
  ServoState state(setup.params);
  for (int i = 0; i < kWarmUpTicks; ++i) play_tick(setup.params, state, stylus.io());
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < kCountedTicks; ++i) play_tick(setup.params, state, stylus.io());
  g_counting = false;
  return g_allocations.load();
}

TEST(ServoAllocation, CountingSeesAnAllocation) {
  g_allocations = 0;
  g_counting = true;
  void* volatile p = std::malloc(64);
  g_counting = false;
  std::free(p);
  EXPECT_EQ(g_allocations.load(), 1);
}

TEST(ServoAllocation, TwoMinutesOfTheModifiedGameUnderVhcAllocateNothing) {
  EXPECT_EQ(allocations_in_play(GameVersion::kModified, "VHC", "novice"), 0);
}

TEST(ServoAllocation, TwoMinutesOfTheOriginalGameUnderReAllocateNothing) {
  EXPECT_EQ(allocations_in_play(GameVersion::kOriginal, "RE", "dominant"), 0);
}

}  // namespace
}  // namespace hb::game
