// The network device over loopback: the protocol's bytes, the workspace
// mapping, forces echoed with their sequence and tick, timeouts, and the
// datagrams it drops (malformed, non-finite, out of workspace, stale).

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

#include "haptics/device_protocol.h"
#include "haptics/realtime_loop.h"
#include "haptics/udp_device.h"

namespace hb::haptics {
namespace {

namespace pr = protocol;

#if defined(__SANITIZE_THREAD__)
constexpr bool kTimingAsserted = false;
#else
constexpr bool kTimingAsserted = true;
#endif
constexpr std::int64_t kMs = 1'000'000;
// Eigen vectors are not zeroed by {}: say it
const Eigen::Vector3d kOrigin = Eigen::Vector3d::Zero();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Polls until pred holds, for at most 5 s: the I/O thread gets to a datagram
// when the VM lets it (stalls of 5-50 ms are seen). The tests then assert
// exact counts; how long it took is never asserted.
template <typename Pred>
bool eventually(Pred pred) {
  const std::int64_t until = monotonic_now_ns() + 5000 * kMs;
  while (!pred()) {
    if (monotonic_now_ns() > until) return false;
    wait_until_ns(monotonic_now_ns() + kMs, 0);
  }
  return true;
}

pr::PositionBytes position_bytes(std::uint64_t sequence, const Eigen::Vector3d& mm) {
  pr::PositionPacket p;
  p.sequence = sequence;
  p.device_time_ns = static_cast<std::int64_t>(sequence) * kMs;
  p.x_mm = mm.x();
  p.y_mm = mm.y();
  p.z_mm = mm.z();
  return pr::encode(p);
}

// a well-formed position packet cut short or padded out to `bytes`
std::vector<std::byte> resized(const pr::PositionBytes& b, std::size_t bytes) {
  std::vector<std::byte> v(b.begin(), b.end());
  v.resize(bytes, std::byte{0});
  return v;
}

std::uint8_t byte_at(const pr::PositionBytes& b, std::size_t i) {
  return static_cast<std::uint8_t>(b[i]);
}

TEST(DeviceProtocol, PositionPacketHasTheDocumentedLittleEndianLayout) {
  pr::PositionPacket p;
  p.sequence = 0x0102030405060708ull;
  p.device_time_ns = -2;
  p.x_mm = 1.0;  // 0x3FF0000000000000
  p.y_mm = -0.0;
  p.z_mm = 12.5;
  const pr::PositionBytes b = pr::encode(p);
  EXPECT_EQ(byte_at(b, 0), 'H');
  EXPECT_EQ(byte_at(b, 1), 'B');
  EXPECT_EQ(byte_at(b, 2), 'D');
  EXPECT_EQ(byte_at(b, 3), 'P');
  EXPECT_EQ(byte_at(b, 4), 1);  // version 1, u16
  EXPECT_EQ(byte_at(b, 5), 0);
  EXPECT_EQ(byte_at(b, 6), 1);     // kind: position
  EXPECT_EQ(byte_at(b, 8), 0x08);  // sequence, lowest byte first
  EXPECT_EQ(byte_at(b, 15), 0x01);
  EXPECT_EQ(byte_at(b, 16), 0xfe);  // -2 in two's complement
  EXPECT_EQ(byte_at(b, 23), 0xff);
  EXPECT_EQ(byte_at(b, 30), 0xf0);  // 1.0: the exponent bytes last
  EXPECT_EQ(byte_at(b, 31), 0x3f);
  EXPECT_EQ(byte_at(b, 39), 0x80);  // -0.0: the sign bit
  const std::optional<pr::PositionPacket> back = pr::decode_position(b);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->sequence, p.sequence);
  EXPECT_EQ(back->device_time_ns, -2);
  EXPECT_EQ(back->x_mm, 1.0);
  EXPECT_TRUE(std::signbit(back->y_mm));
  EXPECT_EQ(back->z_mm, 12.5);
}

TEST(DeviceProtocol, ForcePacketRoundTripsAndBadDatagramsAreRejected) {
  pr::ForcePacket f;
  f.sequence_echo = 77;
  f.tick = 1234;
  f.fx_N = -1.5;
  f.fy_N = 0.25;
  f.fz_N = 3.0;
  f.flags = pr::kFlagSafetyHold;
  pr::ForceBytes b = pr::encode(f);
  EXPECT_EQ(static_cast<std::uint8_t>(b[6]), 2);  // kind: force
  const std::optional<pr::ForcePacket> back = pr::decode_force(b);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->sequence_echo, 77u);
  EXPECT_EQ(back->tick, 1234);
  EXPECT_EQ(back->fx_N, -1.5);
  EXPECT_EQ(back->fy_N, 0.25);
  EXPECT_EQ(back->fz_N, 3.0);
  EXPECT_EQ(back->flags, pr::kFlagSafetyHold);
  // a force packet is not a position packet, a short one is nothing
  EXPECT_FALSE(pr::decode_position(b));
  EXPECT_FALSE(pr::decode_force(std::span<const std::byte>(b).first(40)));
  pr::ForceBytes wrong_version = b;
  wrong_version[4] = std::byte{2};
  EXPECT_FALSE(pr::decode_force(wrong_version));
  pr::ForceBytes wrong_magic = b;
  wrong_magic[0] = std::byte{'X'};
  EXPECT_FALSE(pr::decode_force(wrong_magic));
}

TEST(WorkspaceMapping, HalfTravelSpansTheBoardsHalfSizeAndYIsIgnored) {
  DeviceLimits limits;
  limits.workspace_half_mm = {80.0, 60.0};
  const WorkspaceMapping m = make_workspace_mapping(limits, 80.0, 40.0);
  EXPECT_EQ(device_to_board_u(m, {80.0, 0.0, 60.0}), Eigen::Vector2d(40.0, 20.0));
  EXPECT_EQ(device_to_board_u(m, {-40.0, 55.0, 30.0}), Eigen::Vector2d(-20.0, 10.0));
  EXPECT_EQ(device_to_board_u(m, {-40.0, -99.0, 30.0}), Eigen::Vector2d(-20.0, 10.0));
  WorkspaceMapping shifted = m;
  shifted.device_centre_mm = {10.0, -10.0};
  EXPECT_EQ(device_to_board_u(shifted, {10.0, 0.0, -10.0}), Eigen::Vector2d::Zero());
}

TEST(WorkspaceMapping, AcceptsOneAndAHalfHalfTravelsAroundTheCentreAndNothingNonFinite) {
  DeviceLimits limits;
  limits.workspace_half_mm = {80.0, 60.0};
  WorkspaceMapping m = make_workspace_mapping(limits, 80.0, 40.0);
  m.device_centre_mm = {10.0, -10.0};
  // x and z: 1.5 half-travels either side of the centre, limits included
  EXPECT_TRUE(in_workspace(m, {10.0 + 120.0, 0.0, -10.0 - 90.0}));
  EXPECT_TRUE(in_workspace(m, {10.0 - 120.0, 0.0, -10.0 + 90.0}));
  EXPECT_FALSE(in_workspace(m, {10.0 + 120.5, 0.0, -10.0}));
  EXPECT_FALSE(in_workspace(m, {10.0 - 120.5, 0.0, -10.0}));
  EXPECT_FALSE(in_workspace(m, {10.0, 0.0, -10.0 + 90.5}));
  EXPECT_FALSE(in_workspace(m, {10.0, 0.0, -10.0 - 90.5}));
  // y, ignored by the mapping: 1.5 times the larger half-travel of 0
  EXPECT_TRUE(in_workspace(m, {10.0, 120.0, -10.0}));
  EXPECT_TRUE(in_workspace(m, {10.0, -120.0, -10.0}));
  EXPECT_FALSE(in_workspace(m, {10.0, 120.5, -10.0}));
  EXPECT_FALSE(in_workspace(m, {10.0, -120.5, -10.0}));
  for (const double bad : {kNaN, kInf, -kInf, 1e308, -1e308}) {
    EXPECT_FALSE(in_workspace(m, {bad, 0.0, 0.0})) << bad;
    EXPECT_FALSE(in_workspace(m, {0.0, bad, 0.0})) << bad;
    EXPECT_FALSE(in_workspace(m, {0.0, 0.0, bad})) << bad;
  }
}

// a device on the other end of loopback, written from the protocol document
class TestClient {
 public:
  explicit TestClient(std::uint16_t port) {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
    connect(fd_, reinterpret_cast<const sockaddr*>(&to), sizeof(to));
    timeval tv{1, 0};  // a reply that takes a second is a failure
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  }
  ~TestClient() { close(fd_); }
  TestClient(const TestClient&) = delete;
  TestClient& operator=(const TestClient&) = delete;

  void send_position(std::uint64_t sequence, const Eigen::Vector3d& mm) {
    send_bytes(position_bytes(sequence, mm));
  }
  template <typename Bytes>
  void send_bytes(const Bytes& b) {
    ASSERT_EQ(send(fd_, b.data(), b.size(), 0), static_cast<ssize_t>(b.size()));
  }
  std::optional<pr::ForcePacket> receive() {
    std::byte buf[128];
    const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
    if (n < 0) return std::nullopt;
    return pr::decode_force(std::span<const std::byte>(buf, static_cast<std::size_t>(n)));
  }

 private:
  int fd_ = -1;
};

UdpDeviceParams test_device() {
  UdpDeviceParams p;
  p.port = 0;  // the kernel picks a free port: tests may run in parallel
  p.print_warning = false;
  p.scheduling.fifo_priority = 0;
  DeviceLimits limits;
  limits.workspace_half_mm = {100.0, 100.0};
  p.limits = limits;
  p.mapping = make_workspace_mapping(limits, 80.0, 80.0);
  return p;
}

// the servo's force in these tests: a spring to the board centre, k = 0.1 N/u
Eigen::Vector3d spring_force(const Eigen::Vector2d& hip_u) {
  return {-0.1 * hip_u.x(), 0.0, -0.1 * hip_u.y()};
}

RealtimeParams servo_params() {
  RealtimeParams p;
  p.scheduling.cpu = kNoCpu;
  p.print_warning = false;
  return p;
}

TEST(UdpDevice, RefusesABusyPortWithTheAddressInTheMessage) {
  UdpDevice first(test_device());
  UdpDeviceParams same = test_device();
  same.port = first.port();
  try {
    UdpDevice second(same);
    FAIL() << "bound twice";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())),
              std::string::npos)
        << e.what();
  }
  UdpDeviceParams bad = test_device();
  bad.bind_address = "localhost:1";
  EXPECT_THROW(UdpDevice{bad}, std::invalid_argument);
}

TEST(UdpDevice, AnswersBeforeTheServoWroteWithNoForceYet) {
  UdpDevice device(test_device());
  device.start();
  EXPECT_EQ(device.state(), DeviceState::kWaiting);
  // this thread plays the servo: a force computed before any position arrived
  // (from the default centre held before the first packet) must not reach the device
  EXPECT_EQ(device.read_position_u(0), Eigen::Vector2d::Zero());
  device.write_force_N({1.0, 2.0, 3.0});
  TestClient client(device.port());
  client.send_position(1, {10.0, 0.0, 10.0});
  const std::optional<pr::ForcePacket> f = client.receive();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->flags, pr::kFlagNoForceYet);
  EXPECT_EQ(f->tick, -1);
  EXPECT_EQ(f->fx_N, 0.0);
  EXPECT_EQ(f->fz_N, 0.0);
  EXPECT_TRUE(device.wait_for_first_packet(std::chrono::seconds(1)));
  EXPECT_EQ(device.state(), DeviceState::kLive);
}

// a device whose silence timeout no wait of a loaded machine reaches: the
// tests of the forces' contents, whose servo may be scheduled late
UdpDeviceParams patient_device() {
  UdpDeviceParams p = test_device();
  p.timeout_ns = 10'000'000'000;
  return p;
}

TEST(UdpDevice, PositionsArriveMappedAndForcesComeBackWithTheirSequenceAndTick) {
  UdpDevice device(patient_device());
  device.start();
  TestClient client(device.port());
  RealtimeLoop servo(servo_params());
  std::atomic<std::int64_t> servo_tick{-1};
  std::atomic<std::uint64_t> sequence_read{0};
  servo.start([&](std::int64_t tick) {
    device.write_force_N(spring_force(device.read_position_u(tick)));
    sequence_read.store(device.last_sequence_read(), std::memory_order_relaxed);
    servo_tick.store(tick, std::memory_order_relaxed);
    return true;
  });
  // how soon the servo thread first runs is the scheduler's
  ASSERT_TRUE(eventually([&] { return servo_tick.load() >= 0; }));
  // positions sent, by sequence number; a reply echoes the one its force was computed from
  std::map<std::uint64_t, Eigen::Vector3d> sent;
  int matched = 0;
  std::int64_t last_tick = -1;
  for (std::uint64_t seq = 1; seq <= 300; ++seq) {
    const double a = 0.05 * static_cast<double>(seq);
    const Eigen::Vector3d mm{80.0 * std::cos(a), 30.0, -60.0 * std::sin(a)};
    sent[seq] = mm;
    client.send_position(seq, mm);
    const std::optional<pr::ForcePacket> f = client.receive();
    ASSERT_TRUE(f) << "no reply to " << seq;
    // every reply after the servo read the first position carries a force
    if (seq == 1) {
      ASSERT_TRUE(eventually([&] { return sequence_read.load() >= 1; }));
    }
    if (f->flags != 0) continue;  // the servo had not written yet
    ASSERT_TRUE(sent.count(f->sequence_echo)) << f->sequence_echo;
    ASSERT_LE(f->sequence_echo, seq);
    // the documented mapping: 100 mm half travel onto the 40 u half board, y ignored
    const Eigen::Vector3d& p = sent[f->sequence_echo];
    const Eigen::Vector2d hip_u{p.x() * 0.4, p.z() * 0.4};
    const Eigen::Vector3d expected = spring_force(hip_u);
    EXPECT_NEAR(f->fx_N, expected.x(), 1e-12);
    EXPECT_EQ(f->fy_N, 0.0);
    EXPECT_NEAR(f->fz_N, expected.z(), 1e-12);
    EXPECT_GE(f->tick, last_tick);
    EXPECT_LE(f->tick, servo_tick.load(std::memory_order_relaxed));
    last_tick = f->tick;
    ++matched;
    // pace like a 1 kHz device
    wait_until_ns(monotonic_now_ns() + kMs, 0);
  }
  servo.stop();
  EXPECT_GE(matched, 299);
  const UdpDeviceCounters c = device.counters();
  EXPECT_EQ(c.received, 300u);
  EXPECT_EQ(c.sent, 300u);
  EXPECT_EQ(c.lost, 0u);
  EXPECT_EQ(c.dropped(), 0u);
}

TEST(UdpDevice, CountsGarbageStaleAndLostPackets) {
  UdpDevice device(test_device());
  device.start();
  TestClient client(device.port());
  client.send_position(5, kOrigin);
  ASSERT_TRUE(client.receive());
  client.send_bytes(std::array<std::byte, 10>{});
  client.send_position(4, kOrigin);  // overtaken: older than 5
  client.send_position(9, kOrigin);  // 6, 7, 8 lost
  ASSERT_TRUE(client.receive());
  const UdpDeviceCounters c = device.counters();
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.malformed, 1u);
  EXPECT_EQ(c.stale, 1u);
  EXPECT_EQ(c.lost, 3u);
}

// this thread plays the servo, so which position it reads is exact, not a race
TEST(UdpDevice, DropsAndCountsBadDatagramsAndTheServoKeepsTheLastGoodPosition) {
  UdpDevice device(test_device());
  device.start();
  TestClient client(device.port());
  // 100 mm half travel onto the 40 u half board: 0.4 u per mm
  client.send_position(1, {50.0, 10.0, -25.0});
  ASSERT_TRUE(client.receive());
  const Eigen::Vector2d good_u = device.read_position_u(0);
  ASSERT_EQ(good_u, Eigen::Vector2d(20.0, -10.0));
  device.write_force_N(spring_force(good_u));
  // numbered far ahead: a dropped packet must not advance the sequence
  client.send_position(1000, {kNaN, 0.0, 0.0});
  client.send_position(1001, {0.0, 0.0, kInf});
  client.send_position(1002, {0.0, -kInf, 0.0});
  client.send_position(1003, {1e308, 0.0, 0.0});  // finite: out of workspace
  client.send_position(1004, {0.0, 0.0, -1e308});
  client.send_position(1005, {150.5, 0.0, 0.0});  // just beyond 1.5 x 100 mm
  client.send_position(1006, {0.0, 151.0, 0.0});
  const pr::PositionBytes whole = position_bytes(1007, {50.0, 10.0, -25.0});
  client.send_bytes(resized(whole, 47));   // truncated
  client.send_bytes(resized(whole, 49));   // one byte too many
  client.send_bytes(resized(whole, 600));  // beyond the receive buffer too
  client.send_bytes(resized(whole, 0));    // empty
  ASSERT_TRUE(eventually([&] { return device.counters().dropped() == 11; }))
      << device.counters().dropped();
  // none of them reached the servo: the position and the force computed from it hold
  for (std::int64_t tick = 1; tick <= 3; ++tick) {
    EXPECT_EQ(device.read_position_u(tick), good_u);
    EXPECT_EQ(device.last_sequence_read(), 1u);
    device.write_force_N(spring_force(device.read_position_u(tick)));
  }
  EXPECT_EQ(device.state(), DeviceState::kLive);
  // the next reply answers packet 2 with tick 3's force: no bad datagram was answered
  client.send_position(2, {52.0, 10.0, -25.0});
  const std::optional<pr::ForcePacket> f = client.receive();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->flags, 0u);
  EXPECT_EQ(f->sequence_echo, 1u);
  EXPECT_EQ(f->tick, 3);
  EXPECT_EQ(f->fx_N, spring_force(good_u).x());
  EXPECT_EQ(f->fz_N, spring_force(good_u).z());
  // and packet 2 is taken: it was not made stale by the dropped 1000-1006
  EXPECT_EQ(device.read_position_u(4), Eigen::Vector2d(20.8, -10.0));
  ASSERT_TRUE(eventually([&] { return device.counters().sent == 2; }));
  device.stop();
  const UdpDeviceCounters c = device.counters();
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.malformed, 4u);
  EXPECT_EQ(c.non_finite, 3u);
  EXPECT_EQ(c.out_of_workspace, 4u);
  EXPECT_EQ(c.stale, 0u);
  EXPECT_EQ(c.lost, 0u);
  EXPECT_EQ(c.sent, 3u);  // the two replies and the last zero force of stop()
}

// the servo thread of the real loop reads while bad datagrams arrive between good ones
TEST(UdpDevice, ForcesStayThoseOfGoodPositionsWhileBadDatagramsArriveBetweenThem) {
  UdpDevice device(patient_device());
  device.start();
  TestClient client(device.port());
  RealtimeLoop servo(servo_params());
  // the largest |HIP| the servo ever read, in 1e-9 u; the circle's radius is 32 u
  std::atomic<std::int64_t> max_read_nu{0};
  std::atomic<bool> read_non_finite{false};
  std::atomic<std::uint64_t> sequence_read{0};
  std::atomic<bool> servo_running{false};
  servo.start([&](std::int64_t tick) {
    const Eigen::Vector2d hip_u = device.read_position_u(tick);
    if (!hip_u.allFinite()) read_non_finite.store(true, std::memory_order_relaxed);
    const auto nu = static_cast<std::int64_t>(std::min(hip_u.norm(), 1e9) * 1e9);
    if (nu > max_read_nu.load(std::memory_order_relaxed)) {
      max_read_nu.store(nu, std::memory_order_relaxed);
    }
    device.write_force_N(spring_force(hip_u));
    sequence_read.store(device.last_sequence_read(), std::memory_order_relaxed);
    servo_running.store(true, std::memory_order_relaxed);
    return true;
  });
  ASSERT_TRUE(eventually([&] { return servo_running.load(); }));
  std::map<std::uint64_t, Eigen::Vector3d> good;
  std::uint64_t seq = 0;
  int matched = 0;
  for (int i = 0; i < 300; ++i) {
    // one bad datagram before every good one, six kinds in turn; the bad
    // positions take a sequence number of their own, as a device's would
    switch (i % 6) {
      case 0:
        client.send_position(++seq, {kNaN, 0.0, 0.0});
        break;
      case 1:
        client.send_position(++seq, {0.0, 0.0, -kInf});
        break;
      case 2:
        client.send_position(++seq, {0.0, 1e308, 0.0});
        break;
      case 3:
        client.send_position(++seq, {170.0, 0.0, 0.0});
        break;
      case 4:
        client.send_bytes(resized(position_bytes(seq + 1, kOrigin), 40));
        break;
      default:
        client.send_bytes(resized(position_bytes(seq + 1, kOrigin), 56));
        break;
    }
    const double a = 0.05 * static_cast<double>(i);
    const Eigen::Vector3d mm{80.0 * std::cos(a), 30.0, -80.0 * std::sin(a)};
    good[++seq] = mm;
    client.send_position(seq, mm);
    const std::optional<pr::ForcePacket> f = client.receive();
    ASSERT_TRUE(f) << "no reply to " << seq;
    ASSERT_TRUE(std::isfinite(f->fx_N) && std::isfinite(f->fz_N)) << seq;
    // the first good position is number 2; see the test above
    if (i == 0) {
      ASSERT_TRUE(eventually([&] { return sequence_read.load() >= 2; }));
    }
    if (f->flags != 0) continue;  // the servo had not written yet
    // every force is the spring of a good position, never of a dropped one
    ASSERT_TRUE(good.count(f->sequence_echo)) << f->sequence_echo;
    const Eigen::Vector3d& p = good[f->sequence_echo];
    const Eigen::Vector3d expected = spring_force({p.x() * 0.4, p.z() * 0.4});
    EXPECT_NEAR(f->fx_N, expected.x(), 1e-12);
    EXPECT_NEAR(f->fz_N, expected.z(), 1e-12);
    ++matched;
    wait_until_ns(monotonic_now_ns() + kMs, 0);
  }
  servo.stop();
  EXPECT_GE(matched, 299);
  EXPECT_FALSE(read_non_finite.load());
  EXPECT_LE(max_read_nu.load(), 32'000'000'001);
  ASSERT_TRUE(eventually([&] { return device.counters().sent == 300; }));
  device.stop();
  const UdpDeviceCounters c = device.counters();
  EXPECT_EQ(c.received, 300u);
  EXPECT_EQ(c.non_finite, 100u);
  EXPECT_EQ(c.out_of_workspace, 100u);
  EXPECT_EQ(c.malformed, 100u);
  EXPECT_EQ(c.stale, 0u);
  // the dropped positions' numbers are gaps between accepted packets; the
  // first, numbered 1, comes before any accepted packet and is no gap
  EXPECT_EQ(c.lost, 199u);
}

TEST(UdpDevice, BadDatagramsAreNoFirstPacket) {
  UdpDeviceParams p = test_device();
  p.start_timeout_ns = 100 * kMs;
  UdpDevice device(p);
  device.start();
  TestClient client(device.port());
  client.send_position(1, {kNaN, 0.0, 0.0});
  client.send_position(2, {1e308, 0.0, 0.0});
  client.send_bytes(resized(position_bytes(3, kOrigin), 47));
  ASSERT_TRUE(eventually([&] { return device.counters().dropped() == 3; }));
  EXPECT_NE(device.state(), DeviceState::kLive);
  EXPECT_FALSE(device.wait_for_first_packet(std::chrono::seconds(5)));
  EXPECT_TRUE(device.timed_out());
  EXPECT_EQ(device.counters().received, 0u);
  EXPECT_EQ(device.counters().sent, 0u);
}

// sequences 1..10 at the centre, each answered; returns the clock read before
// the last send: the device stamps a packet when it arrives, which is no
// earlier, so the silence it measures is at least as long as the caller's
std::int64_t send_ten_good(TestClient& client) {
  std::int64_t last_sent = 0;
  for (std::uint64_t seq = 1; seq <= 10; ++seq) {
    last_sent = monotonic_now_ns();
    client.send_position(seq, kOrigin);
    EXPECT_TRUE(client.receive());
  }
  return last_sent;
}

TEST(UdpDevice, SilenceLongerThanTheTimeoutLatchesTimedOutAndZeroForce) {
  UdpDevice device(test_device());
  device.start();
  TestClient client(device.port());
  device.write_force_N({1.0, 2.0, 3.0});
  const std::int64_t last_sent = send_ten_good(client);
  EXPECT_EQ(device.state(), DeviceState::kLive);
  while (!device.timed_out() && monotonic_now_ns() - last_sent < 2000 * kMs) {
    wait_until_ns(monotonic_now_ns() + kMs, 0);
  }
  const std::int64_t silence = monotonic_now_ns() - last_sent;
  ASSERT_TRUE(device.timed_out());
  EXPECT_GE(silence, 100 * kMs);
  if (kTimingAsserted) {
    EXPECT_LT(silence, 150 * kMs);
  }
  // packets again do not revive it, and only zero force goes out
  client.send_position(11, kOrigin);
  const std::optional<pr::ForcePacket> f = client.receive();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->flags, pr::kFlagSafetyHold);
  EXPECT_EQ(f->fx_N, 0.0);
  EXPECT_EQ(f->fz_N, 0.0);
  EXPECT_EQ(device.state(), DeviceState::kTimedOut);
}

// only good datagrams are signs of life: a device that sends nothing but
// garbage for longer than the timeout has gone silent
TEST(UdpDevice, ABurstOfBadDatagramsLongerThanTheTimeoutLatchesTimedOut) {
  UdpDevice device(test_device());
  device.start();
  TestClient client(device.port());
  device.write_force_N({1.0, 2.0, 3.0});
  const std::int64_t last_good = send_ten_good(client);
  EXPECT_EQ(device.state(), DeviceState::kLive);
  // a bad datagram about every millisecond, far more often than the 100 ms
  // timeout: were any of them taken as a sign of life, this would run the
  // whole 2 s and fail below
  std::uint64_t bad = 0;
  std::uint64_t seq = 10;
  while (!device.timed_out() && monotonic_now_ns() - last_good < 2000 * kMs) {
    switch (bad % 4) {
      case 0:
        client.send_position(++seq, {kNaN, 0.0, 0.0});
        break;
      case 1:
        client.send_position(++seq, {0.0, 0.0, 1e308});
        break;
      case 2:
        client.send_position(++seq, {0.0, 0.0, 200.0});
        break;
      default:
        client.send_bytes(resized(position_bytes(seq + 1, kOrigin), 47));
        break;
    }
    ++bad;
    wait_until_ns(monotonic_now_ns() + kMs, 0);
  }
  const std::int64_t silence = monotonic_now_ns() - last_good;
  ASSERT_TRUE(device.timed_out());
  EXPECT_GE(silence, 100 * kMs);
  ASSERT_TRUE(eventually([&] { return device.counters().dropped() == bad; }));
  EXPECT_GT(bad, 0u);
  // a good packet now gets zero force, as after silence, and does not revive it
  client.send_position(++seq, kOrigin);
  const std::optional<pr::ForcePacket> f = client.receive();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->flags, pr::kFlagSafetyHold);
  EXPECT_EQ(f->fx_N, 0.0);
  EXPECT_EQ(f->fz_N, 0.0);
  EXPECT_EQ(device.state(), DeviceState::kTimedOut);
  EXPECT_EQ(device.counters().received, 11u);
}

TEST(UdpDevice, NoFirstPacketWithinTheStartTimeoutIsATimeout) {
  UdpDeviceParams p = test_device();
  p.start_timeout_ns = 100 * kMs;
  UdpDevice device(p);
  // the start timeout runs from start()
  const std::int64_t t0 = monotonic_now_ns();
  device.start();
  EXPECT_FALSE(device.wait_for_first_packet(std::chrono::seconds(5)));
  const std::int64_t waited = monotonic_now_ns() - t0;
  EXPECT_TRUE(device.timed_out());
  EXPECT_GE(waited, 100 * kMs);
  if (kTimingAsserted) {
    EXPECT_LT(waited, 1000 * kMs);
  }
}

TEST(UdpDevice, HoldZeroForceFromAnotherThreadZeroesTheReplies) {
  UdpDevice device(test_device());
  device.start();
  TestClient client(device.port());
  client.send_position(1, kOrigin);
  ASSERT_TRUE(client.receive());
  // this thread plays the servo: a force computed from packet 1
  device.read_position_u(0);
  device.write_force_N({1.0, 2.0, 3.0});
  client.send_position(2, kOrigin);
  std::optional<pr::ForcePacket> f = client.receive();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->fz_N, 3.0);
  EXPECT_EQ(f->sequence_echo, 1u);
  EXPECT_EQ(f->tick, 0);
  std::jthread watchdog([&] { device.hold_zero_force(); });
  watchdog.join();
  client.send_position(3, kOrigin);
  f = client.receive();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->flags, pr::kFlagSafetyHold);
  EXPECT_EQ(f->fz_N, 0.0);
}

TEST(UdpDevice, SendsALastZeroForceWhenStopped) {
  UdpDevice device(test_device());
  device.start();
  TestClient client(device.port());
  device.write_force_N({1.0, 0.0, 0.0});
  client.send_position(1, kOrigin);
  ASSERT_TRUE(client.receive());
  device.stop();
  const std::optional<pr::ForcePacket> f = client.receive();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->flags, pr::kFlagSafetyHold);
  EXPECT_EQ(f->fx_N, 0.0);
}

struct ClientRun {
  int forces = 0;   // force lines printed
  int checked = 0;  // of them, forces the servo computed (flags 0), all checked
  std::string summary;
  int status = -1;
};

// Runs the reference client's 50 mm circle of period 0.5 s at 500 Hz against
// the device, `more` added to its arguments, and checks every force it prints
// against the spring force of the position it echoes (the circle is a function
// of the sequence). With bad_every, no force may echo a multiple of it: those
// packets were bad.
ClientRun run_reference_client(std::uint16_t port, const std::string& more,
                               std::uint64_t bad_every) {
  const std::string command = std::string("python3 ") + HB_SOURCE_DIR +
                              "/scripts/udp-reference-client --port " + std::to_string(port) +
                              " --circle 50 --period 0.5 --rate 500 " + more;
  ClientRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "popen " << command;
    return run;
  }
  char line[256];
  while (std::fgets(line, sizeof(line), pipe) != nullptr) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word == "summary") run.summary = line;
    if (word != "force") continue;
    std::uint64_t echo = 0;
    std::int64_t tick = 0;
    double fx = 0, fy = 0, fz = 0;
    unsigned flags = 0;
    in >> echo >> tick >> fx >> fy >> fz >> flags;
    ++run.forces;
    if (flags != 0) continue;
    if (bad_every > 0) {
      EXPECT_NE(echo % bad_every, 0u) << "a force from a bad packet: " << line;
    }
    // the client's circle: t = (n - 1) / rate, x = r cos, z = r sin
    const double t = static_cast<double>(echo - 1) / 500.0;
    const double phase = 2.0 * std::numbers::pi * t / 0.5;
    const Eigen::Vector2d hip_u{50.0 * std::cos(phase) * 0.4, 50.0 * std::sin(phase) * 0.4};
    EXPECT_NEAR(fx, spring_force(hip_u).x(), 1e-9) << line;
    EXPECT_NEAR(fz, spring_force(hip_u).z(), 1e-9) << line;
    EXPECT_GE(tick, 0);
    ++run.checked;
  }
  run.status = pclose(pipe);
  return run;
}

// the reference client plays its circle; every force it prints must be the
// spring force of its own position
TEST(UdpDevice, ReferenceClientCircleGetsTheForcesOfItsOwnPositions) {
  UdpDevice device(test_device());
  device.start();
  RealtimeLoop servo(servo_params());
  servo.start([&](std::int64_t tick) {
    device.write_force_N(spring_force(device.read_position_u(tick)));
    return true;
  });
  const ClientRun run = run_reference_client(device.port(), "--duration 1", 0);
  servo.stop();
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.summary.find("sent=500 received=500"), std::string::npos) << run.summary;
  EXPECT_EQ(run.forces, 500);
  EXPECT_GT(run.checked, 400);
}

// its --bad: every fifth packet at x = 1e308 is dropped unanswered and
// counted, and the forces of the others are those of their own positions
TEST(UdpDevice, ReferenceClientBadPacketsAreDroppedUnansweredAndCounted) {
  UdpDevice device(test_device());
  device.start();
  RealtimeLoop servo(servo_params());
  servo.start([&](std::int64_t tick) {
    device.write_force_N(spring_force(device.read_position_u(tick)));
    return true;
  });
  const ClientRun run = run_reference_client(device.port(), "--duration 0.4 --bad huge:5", 5);
  servo.stop();
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.summary.find("sent=200 received=160"), std::string::npos) << run.summary;
  EXPECT_NE(run.summary.find("bad=40"), std::string::npos) << run.summary;
  EXPECT_EQ(run.forces, 160);
  EXPECT_GT(run.checked, 120);
  device.stop();
  const UdpDeviceCounters c = device.counters();
  EXPECT_EQ(c.received, 160u);
  EXPECT_EQ(c.out_of_workspace, 40u);
  EXPECT_EQ(c.dropped(), 40u);
}

}  // namespace
}  // namespace hb::haptics
