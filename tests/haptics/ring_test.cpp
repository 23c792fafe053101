// The SPSC ring and the triple buffer: order, counted loss, no tearing, across threads.

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "haptics/spsc_ring.h"
#include "haptics/triple_buffer.h"

namespace hb::haptics {
namespace {

#if defined(__SANITIZE_THREAD__)
// TSAN runs code 5-15x slower: fewer items, same checks
constexpr std::uint64_t kStressItems = 200'000;
#else
constexpr std::uint64_t kStressItems = 2'000'000;
#endif

TEST(SpscRing, KeepsFifoOrderAcrossManyWrapArounds) {
  SpscRing<std::uint64_t> ring(8);
  std::uint64_t next_in = 0;
  std::uint64_t next_out = 0;
  for (int round = 0; round < 100; ++round) {
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(ring.try_push(next_in++));
    std::uint64_t v = 0;
    for (int i = 0; i < 5; ++i) {
      ASSERT_TRUE(ring.try_pop(v));
      EXPECT_EQ(v, next_out++);
    }
  }
  std::uint64_t v = 0;
  EXPECT_FALSE(ring.try_pop(v));
  EXPECT_EQ(ring.dropped(), 0u);
}

TEST(SpscRing, CountsTheItemsDroppedWhenFull) {
  SpscRing<int> ring(8);
  int accepted = 0;
  for (int i = 0; i < 20; ++i) accepted += ring.push_or_drop(i) ? 1 : 0;
  EXPECT_EQ(accepted, 8);
  EXPECT_EQ(ring.dropped(), 12u);
  EXPECT_EQ(ring.size_approx(), 8u);
  // the oldest items are kept, the refused ones are the newest
  for (int i = 0; i < 8; ++i) {
    int v = -1;
    ASSERT_TRUE(ring.try_pop(v));
    EXPECT_EQ(v, i);
  }
  // room again after draining
  EXPECT_TRUE(ring.push_or_drop(99));
  EXPECT_EQ(ring.dropped(), 12u);
}

TEST(SpscRing, LosesNothingAcrossThreadsWhenTheProducerWaitsForRoom) {
  SpscRing<std::uint64_t> ring(1024);
  std::jthread producer([&] {
    for (std::uint64_t i = 0; i < kStressItems; ++i) {
      while (!ring.try_push(i)) std::this_thread::yield();
    }
  });
  std::uint64_t expected = 0;
  std::uint64_t out_of_order = 0;
  while (expected < kStressItems) {
    std::uint64_t v = 0;
    if (!ring.try_pop(v)) continue;
    out_of_order += v == expected ? 0 : 1;
    expected = v + 1;
  }
  producer.join();
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(expected, kStressItems);
  EXPECT_EQ(ring.dropped(), 0u);
}

// the log writer's case: the servo never waits; a stalled writer loses counted samples
TEST(SpscRing, StalledConsumerLosesCountedItemsAndKeepsOrder) {
  constexpr std::uint64_t kItems = 50'000;
  constexpr std::uint64_t kStallAt = 5'000;
  SpscRing<std::uint64_t> ring(1024);
  std::atomic<std::uint64_t> offered{0};
  std::jthread producer([&] {
    for (std::uint64_t i = 0; i < kItems; ++i) {
      ring.push_or_drop(i);
      offered.store(i + 1, std::memory_order_release);
    }
  });
  std::vector<std::uint64_t> got;
  got.reserve(kItems);
  bool stalled = false;
  while (got.size() + ring.dropped() < kItems || ring.size_approx() > 0) {
    std::uint64_t v = 0;
    if (ring.try_pop(v)) got.push_back(v);
    if (!stalled && got.size() == kStallAt) {
      // stall until the producer has offered twice the capacity more: loss is certain
      const std::uint64_t from = offered.load(std::memory_order_acquire);
      while (offered.load(std::memory_order_acquire) < std::min(kItems, from + 2048)) {
        std::this_thread::yield();
      }
      stalled = true;
    }
  }
  producer.join();
  EXPECT_GT(ring.dropped(), 0u);
  EXPECT_EQ(got.size() + ring.dropped(), kItems);
  for (std::size_t i = 1; i < got.size(); ++i) ASSERT_LT(got[i - 1], got[i]) << "at " << i;
}

// a snapshot with an invariant a torn copy would break
struct Snapshot {
  std::uint64_t sequence = 0;
  std::array<std::uint64_t, 15> fields{};
  void fill(std::uint64_t s) {
    sequence = s;
    for (std::size_t i = 0; i < fields.size(); ++i) fields[i] = s * (i + 1);
  }
  bool consistent() const {
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (fields[i] != sequence * (i + 1)) return false;
    }
    return true;
  }
};

TEST(TripleBuffer, ReaderGetsTheNewestAndKnowsWhenItIsFresh) {
  TripleBuffer<int> buffer(-1);
  int v = 0;
  EXPECT_FALSE(buffer.read(v));
  EXPECT_EQ(v, -1);
  buffer.write(1);
  buffer.write(2);
  EXPECT_TRUE(buffer.read(v));
  EXPECT_EQ(v, 2);
  EXPECT_FALSE(buffer.read(v));
  EXPECT_EQ(v, 2);
  buffer.back() = 3;
  buffer.publish();
  EXPECT_TRUE(buffer.read(v));
  EXPECT_EQ(v, 3);
}

TEST(TripleBuffer, NeverTearsAndNeverGoesBackInTime) {
  TripleBuffer<Snapshot> buffer;
  std::atomic<bool> done{false};
  std::jthread writer([&] {
    for (std::uint64_t s = 1; s <= kStressItems; ++s) {
      buffer.back().fill(s);
      buffer.publish();
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t torn = 0;
  std::uint64_t backwards = 0;
  std::uint64_t fresh = 0;
  std::uint64_t last = 0;
  for (;;) {
    const bool finished = done.load(std::memory_order_acquire);
    if (buffer.update()) ++fresh;
    const Snapshot& s = buffer.front();
    torn += s.consistent() ? 0u : 1u;
    backwards += s.sequence < last ? 1 : 0;
    last = s.sequence;
    if (finished && !buffer.update()) break;
  }
  writer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_GT(fresh, 1u);
  // after the writer is done the reader holds the very last snapshot
  EXPECT_EQ(buffer.front().sequence, kStressItems);
}

}  // namespace
}  // namespace hb::haptics
