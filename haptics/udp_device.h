#pragma once
// A haptic device on the network: a device process (a real device's driver,
// or scripts/udp-reference-client) sends its stylus position over UDP and gets
// the force back, in the protocol of docs/device-protocol.md.
//
// The servo thread may make no system call but its deadline wait, so the
// socket lives on an I/O thread of its own. That thread receives position
// packets and publishes the newest through a triple buffer; read_position_u
// only takes the newest value. write_force_N stores the force into a second
// triple buffer, and the I/O thread answers every position packet it receives
// with the newest force (one force packet per position packet: the device's
// own servo clock paces the exchange).
//
// Timeouts: before the first packet the device is waiting (for at most
// start_timeout); after it, a silence longer than timeout latches the
// timed-out state, and from then on only zero force is sent. Only accepted
// position packets break a silence: a datagram dropped as malformed, not
// finite, outside the workspace or stale is no sign of life, so the servo
// keeps the last good position and a burst of bad ones times out. state() and
// timed_out() read atomics and the vDSO clock: the servo thread may poll them
// every tick.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include <netinet/in.h>

#include <Eigen/Core>

#include "haptics/cache_line.h"
#include "haptics/device_protocol.h"
#include "haptics/realtime_loop.h"
#include "haptics/stylus.h"
#include "haptics/triple_buffer.h"

namespace hb::haptics {

// Device millimetres to board units (docs/device-protocol.md, "Workspace").
// Axes: the device frame is x right, y up, z toward the user, as the board's
// (x right, y up, z toward the viewer). Device x maps to board x and device z
// to board z, each scaled so the usable half-travel spans the board's
// half-size; device y (height above the board plane) is ignored.
struct WorkspaceMapping {
  // half the usable travel along device x and z (mm)
  Eigen::Vector2d device_half_mm = DeviceLimits{}.workspace_half_mm;
  // half the board's width (x) and depth (z), board units
  Eigen::Vector2d board_half_u{40.0, 40.0};
  // the device position (x, z) that maps to the board's centre (mm)
  Eigen::Vector2d device_centre_mm{0.0, 0.0};
};

WorkspaceMapping make_workspace_mapping(const DeviceLimits& limits, double board_width_u,
                                        double board_depth_u);
// not clamped: a stylus beyond the travel maps beyond the board's edge
Eigen::Vector2d device_to_board_u(const WorkspaceMapping& m,
                                  const Eigen::Vector3d& device_mm) noexcept;

// How far beyond its nominal half-travel a position is still taken as the
// stylus's (docs/device-protocol.md, "What is dropped"): 1.5 x clears every
// default of docs/devices.md (the Premium 1.5's 120 mm reach is 1.2 x its
// 100 mm half-travel, the Touch's 75 mm is 1.0 x) and keeps the HIP within a
// quarter of the board beyond its edge. risk: a device mapped with a
// half-travel well under its reach (a Premium 3.0 at 100 mm) has its far
// positions dropped; give it its reach as workspace_half_mm.
inline constexpr double kWorkspaceAcceptFactor = 1.5;

// true when the position is finite and within kWorkspaceAcceptFactor times
// the half-travel of the mapping's centre along x and z, and within that
// many times the larger half-travel of y = 0 along y (limits inclusive)
bool in_workspace(const WorkspaceMapping& m, const Eigen::Vector3d& device_mm) noexcept;

struct UdpDeviceParams {
  // loopback by default: nothing leaves the machine unless asked
  std::string bind_address = "127.0.0.1";
  // risk: an unregistered port that may be taken; 0 lets the kernel pick (tests)
  std::uint16_t port = 47474;
  // risk: 100 ms is a hundred device cycles; shorter trips on a loaded desktop,
  // longer leaves a person holding a stale force for a noticeable time
  std::int64_t timeout_ns = 100'000'000;
  // how long the device may take to send its first packet after start()
  std::int64_t start_timeout_ns = 10'000'000'000;
  // the I/O thread wakes at least this often to check timeouts and stop requests
  std::int64_t poll_ns = 2'000'000;
  WorkspaceMapping mapping;
  DeviceLimits limits;
  // below the servo thread (80), above everything else of ours
  SchedulingRequest scheduling{70, kNoCpu, false, "hb-udp-io"};
  bool print_warning = true;
};

enum class DeviceState { kWaiting, kLive, kTimedOut };
const char* to_string(DeviceState s) noexcept;

// What the I/O thread did with the datagrams it received: every datagram is
// counted once, in received or in exactly one reason for dropping it (the
// reasons tried in the order of their fields; docs/device-protocol.md,
// "What is dropped").
// Dropped datagrams get no reply and do not count as signs of life.
struct UdpDeviceCounters {
  std::uint64_t received = 0;          // position packets accepted
  std::uint64_t malformed = 0;         // wrong size, magic, version or kind
  std::uint64_t non_finite = 0;        // a NaN or Inf in x, y or z
  std::uint64_t out_of_workspace = 0;  // finite, but outside in_workspace()
  std::uint64_t stale = 0;             // not newer than an accepted packet (reordered)
  std::uint64_t lost = 0;              // sequence numbers skipped between accepted packets
  std::uint64_t sent = 0;              // force packets sent
  std::uint64_t send_errors = 0;       // force packets the kernel did not take
  // every datagram that was not accepted
  constexpr std::uint64_t dropped() const noexcept {
    return malformed + non_finite + out_of_workspace + stale;
  }
};

// what crosses from the I/O thread to the servo thread, and back
struct UdpPositionSnapshot {
  std::uint64_t sequence = 0;
  std::int64_t device_time_ns = 0;
  Eigen::Vector3d device_mm{0.0, 0.0, 0.0};
  // before the first packet: the board's centre, and valid is false
  Eigen::Vector2d board_u{0.0, 0.0};
  bool valid = false;
};
struct UdpForceSnapshot {
  Eigen::Vector3d force_N{0.0, 0.0, 0.0};
  std::int64_t tick = -1;
  std::uint64_t sequence_echo = 0;
  // false until the servo wrote a force computed from a received position
  bool written = false;
};

class UdpDevice final : public Stylus {
 public:
  // opens and binds the socket; throws std::system_error (or std::invalid_argument
  // for a bad address) with a one-line message naming the address and port
  explicit UdpDevice(const UdpDeviceParams& params);
  // stops the I/O thread (sending a last zero force) and closes the socket
  ~UdpDevice() override;
  UdpDevice(const UdpDevice&) = delete;
  UdpDevice& operator=(const UdpDevice&) = delete;

  // the bound port (the kernel's choice when params.port was 0)
  std::uint16_t port() const noexcept { return port_; }
  // starts the I/O thread; the start timeout runs from here
  SchedulingGranted start();
  // ends the I/O thread after it sent a zero force with the safety-hold flag
  void stop();
  // blocks the calling thread (not the servo thread) until the first packet
  // arrived (true), or until the start timeout or `timeout` passed (false)
  bool wait_for_first_packet(std::chrono::nanoseconds timeout) const;

  // Stylus, called by the servo thread
  Eigen::Vector2d read_position_u(std::int64_t tick) noexcept override;
  void write_force_N(const Eigen::Vector3d& force_N) noexcept override;
  DeviceLimits limits() const noexcept override { return params_.limits; }

  // any thread, no system call
  DeviceState state() const noexcept;
  bool timed_out() const noexcept { return state() == DeviceState::kTimedOut; }
  // from now on only zero force is sent (latched): the watchdog's action
  void hold_zero_force() noexcept { hold_.store(true, std::memory_order_release); }
  bool holding_zero_force() const noexcept { return hold_.load(std::memory_order_acquire); }
  // any thread, at any time (each field is read on its own: a snapshot taken
  // while datagrams arrive may be one datagram apart between fields); exact
  // once stop() returned
  UdpDeviceCounters counters() const noexcept;
  // the sequence number of the position the servo thread read last (servo thread)
  std::uint64_t last_sequence_read() const noexcept { return servo_.sequence; }

 private:
  using PositionSnapshot = UdpPositionSnapshot;
  using ForceSnapshot = UdpForceSnapshot;
  // the servo thread's own memory of what it read last
  struct ServoSide {
    std::int64_t tick = -1;
    std::uint64_t sequence = 0;
    bool valid = false;
  };

  void run(const std::stop_token& stop);
  void receive_all();
  void handle(std::span<const std::byte> datagram, const sockaddr_in& from, std::int64_t now_ns);
  void reply(std::uint64_t trigger_sequence);
  void check_timeouts(std::int64_t now_ns) noexcept;
  void send(const protocol::ForcePacket& packet) noexcept;

  UdpDeviceParams params_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  TripleBuffer<PositionSnapshot> position_;
  TripleBuffer<ForceSnapshot> force_;
  ServoSide servo_;

  // I/O thread only
  std::uint64_t last_sequence_ = 0;
  bool have_peer_ = false;
  sockaddr_in peer_{};

  // shared: written by the I/O thread (and hold_ by anyone), read by all
  alignas(kCacheLine_bytes) std::atomic<std::int64_t> start_ns_{0};
  std::atomic<std::int64_t> last_packet_ns_{0};
  std::atomic<bool> timed_out_{false};
  std::atomic<bool> hold_{false};
  std::atomic<bool> scheduled_{false};
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> malformed_{0};
  std::atomic<std::uint64_t> non_finite_{0};
  std::atomic<std::uint64_t> out_of_workspace_{0};
  std::atomic<std::uint64_t> stale_{0};
  std::atomic<std::uint64_t> lost_{0};
  std::atomic<std::uint64_t> sent_{0};
  std::atomic<std::uint64_t> send_errors_{0};
  SchedulingGranted granted_;
  std::jthread thread_;
};

}  // namespace hb::haptics
