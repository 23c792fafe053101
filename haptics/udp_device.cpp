#include "haptics/udp_device.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace hb::haptics {

namespace {

// a datagram larger than any packet of ours, so an oversized one is seen as such and dropped
constexpr std::size_t kReceiveBuffer_bytes = 512;
constexpr std::int64_t kNsPerMs = 1'000'000;
// a flood of datagrams is drained this many at a time, so timeouts and stop
// requests are still looked at between them (a 1 kHz device sends 2 per poll)
constexpr int kMaxDatagramsPerWake = 64;
// wait_for_first_packet looks this often; it runs before the loop starts, off the servo thread
constexpr std::chrono::milliseconds kFirstPacketPoll{1};

std::string where(const UdpDeviceParams& p) {
  return p.bind_address + ":" + std::to_string(p.port);
}

}  // namespace

const char* to_string(DeviceState s) noexcept {
  switch (s) {
    case DeviceState::kWaiting:
      return "waiting for the first packet";
    case DeviceState::kLive:
      return "live";
    case DeviceState::kTimedOut:
      return "timed out";
  }
  return "unknown";
}

WorkspaceMapping make_workspace_mapping(const DeviceLimits& limits, double board_width_u,
                                        double board_depth_u) {
  assert(limits.workspace_half_mm.minCoeff() > 0.0);
  WorkspaceMapping m;
  m.device_half_mm = limits.workspace_half_mm;
  m.board_half_u = {0.5 * board_width_u, 0.5 * board_depth_u};
  return m;
}

Eigen::Vector2d device_to_board_u(const WorkspaceMapping& m,
                                  const Eigen::Vector3d& device_mm) noexcept {
  const Eigen::Vector2d plane_mm{device_mm.x(), device_mm.z()};
  return (plane_mm - m.device_centre_mm)
      .cwiseProduct(m.board_half_u)
      .cwiseQuotient(m.device_half_mm);
}

bool in_workspace(const WorkspaceMapping& m, const Eigen::Vector3d& device_mm) noexcept {
  // NaN fails every comparison and Inf exceeds every bound: never inside
  const Eigen::Vector2d plane_mm{device_mm.x(), device_mm.z()};
  const Eigen::Vector2d reach_mm = kWorkspaceAcceptFactor * m.device_half_mm;
  const double reach_y_mm = kWorkspaceAcceptFactor * m.device_half_mm.maxCoeff();
  return ((plane_mm - m.device_centre_mm).cwiseAbs().array() <= reach_mm.array()).all() &&
         std::abs(device_mm.y()) <= reach_y_mm;
}

UdpDevice::UdpDevice(const UdpDeviceParams& params) : params_(params) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(params.port);
  if (inet_pton(AF_INET, params.bind_address.c_str(), &addr.sin_addr) != 1) {
    throw std::invalid_argument("udp device: bad IPv4 bind address '" + params.bind_address + "'");
  }
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "udp device: socket");
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    const int err = errno;
    close(fd_);
    throw std::system_error(err, std::generic_category(), "udp device: bind " + where(params));
  }
  sockaddr_in bound{};
  socklen_t len = sizeof(bound);
  getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  port_ = ntohs(bound.sin_port);
}

UdpDevice::~UdpDevice() {
  stop();
  close(fd_);
}

SchedulingGranted UdpDevice::start() {
  assert(!thread_.joinable() && "start() once");
  start_ns_.store(monotonic_now_ns(), std::memory_order_release);
  thread_ = std::jthread([this](const std::stop_token& st) { run(st); });
  scheduled_.wait(false, std::memory_order_acquire);
  if (params_.print_warning && !granted_.warning.empty()) {
    std::fprintf(stderr, "%s\n", granted_.warning.c_str());
  }
  return granted_;
}

void UdpDevice::stop() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

bool UdpDevice::wait_for_first_packet(std::chrono::nanoseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const DeviceState s = state();
    if (s == DeviceState::kLive) return true;
    if (s == DeviceState::kTimedOut && received_.load(std::memory_order_acquire) == 0) return false;
    if (s == DeviceState::kTimedOut) return true;
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(kFirstPacketPoll);
  }
}

Eigen::Vector2d UdpDevice::read_position_u(std::int64_t tick) noexcept {
  position_.update();
  const PositionSnapshot& p = position_.front();
  servo_.tick = tick;
  servo_.sequence = p.sequence;
  servo_.valid = p.valid;
  return p.board_u;
}

void UdpDevice::write_force_N(const Eigen::Vector3d& force_N) noexcept {
  ForceSnapshot& f = force_.back();
  f.force_N = force_N;
  f.tick = servo_.tick;
  f.sequence_echo = servo_.sequence;
  // a force computed from the default centre position (held until the first packet) is never sent
  f.written = servo_.valid;
  force_.publish();
}

DeviceState UdpDevice::state() const noexcept {
  if (timed_out_.load(std::memory_order_acquire)) return DeviceState::kTimedOut;
  const std::int64_t now = monotonic_now_ns();
  const std::int64_t last = last_packet_ns_.load(std::memory_order_acquire);
  if (last == 0) {
    const std::int64_t start = start_ns_.load(std::memory_order_acquire);
    const bool late = start != 0 && now - start > params_.start_timeout_ns;
    return late ? DeviceState::kTimedOut : DeviceState::kWaiting;
  }
  // seen here too, not only when the I/O thread latches it: a stuck I/O thread still times out
  return now - last > params_.timeout_ns ? DeviceState::kTimedOut : DeviceState::kLive;
}

UdpDeviceCounters UdpDevice::counters() const noexcept {
  UdpDeviceCounters c;
  c.received = received_.load(std::memory_order_relaxed);
  c.malformed = malformed_.load(std::memory_order_relaxed);
  c.non_finite = non_finite_.load(std::memory_order_relaxed);
  c.out_of_workspace = out_of_workspace_.load(std::memory_order_relaxed);
  c.stale = stale_.load(std::memory_order_relaxed);
  c.lost = lost_.load(std::memory_order_relaxed);
  c.sent = sent_.load(std::memory_order_relaxed);
  c.send_errors = send_errors_.load(std::memory_order_relaxed);
  return c;
}

void UdpDevice::run(const std::stop_token& stop) {
  granted_ = apply_scheduling(params_.scheduling);
  scheduled_.store(true, std::memory_order_release);
  scheduled_.notify_all();

  const int poll_ms = static_cast<int>(std::max<std::int64_t>(1, params_.poll_ns / kNsPerMs));
  while (!stop.stop_requested()) {
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = poll(&pfd, 1, poll_ms);
    if (ready > 0) receive_all();
    check_timeouts(monotonic_now_ns());
  }
  // the last word to the device is zero force, whatever ended the run
  hold_zero_force();
  if (have_peer_) reply(last_sequence_);
}

void UdpDevice::receive_all() {
  std::byte buf[kReceiveBuffer_bytes];
  for (int i = 0; i < kMaxDatagramsPerWake; ++i) {
    sockaddr_in from{};
    socklen_t len = sizeof(from);
    const ssize_t n =
        recvfrom(fd_, buf, sizeof(buf), MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) return;  // EAGAIN: drained; other errors: poll reports them again
    handle({buf, static_cast<std::size_t>(n)}, from, monotonic_now_ns());
  }
}

void UdpDevice::handle(std::span<const std::byte> datagram, const sockaddr_in& from,
                       std::int64_t now_ns) {
  const std::optional<protocol::PositionPacket> p = protocol::decode_position(datagram);
  if (!p) {
    malformed_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  // A position the stylus cannot have is dropped before its sequence is looked
  // at: it neither advances the sequence (a garbage number would make every
  // later packet stale) nor counts as a sign of life, and the servo keeps
  // reading the last good position, so the force does not jump.
  const Eigen::Vector3d device_mm{p->x_mm, p->y_mm, p->z_mm};
  if (!device_mm.allFinite()) {
    non_finite_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  if (!in_workspace(params_.mapping, device_mm)) {
    out_of_workspace_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const bool first = received_.load(std::memory_order_relaxed) == 0;
  if (!first && p->sequence <= last_sequence_) {
    // a datagram overtaken by a newer one: its position is out of date
    stale_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  // a packet after a silence longer than the timeout does not revive the device
  check_timeouts(now_ns);
  if (!first && p->sequence > last_sequence_ + 1) {
    lost_.fetch_add(p->sequence - last_sequence_ - 1, std::memory_order_relaxed);
  }
  last_sequence_ = p->sequence;
  PositionSnapshot& s = position_.back();
  s.sequence = p->sequence;
  s.device_time_ns = p->device_time_ns;
  s.device_mm = device_mm;
  s.board_u = device_to_board_u(params_.mapping, s.device_mm);
  s.valid = true;
  position_.publish();
  last_packet_ns_.store(now_ns, std::memory_order_release);
  received_.fetch_add(1, std::memory_order_acq_rel);
  peer_ = from;
  have_peer_ = true;
  reply(p->sequence);
}

void UdpDevice::reply(std::uint64_t trigger_sequence) {
  force_.update();
  const ForceSnapshot& f = force_.front();
  protocol::ForcePacket out;
  out.sequence_echo = f.written ? f.sequence_echo : trigger_sequence;
  out.tick = f.written ? f.tick : -1;
  const bool hold = holding_zero_force() || timed_out_.load(std::memory_order_acquire);
  if (hold) {
    out.flags |= protocol::kFlagSafetyHold;
  } else if (!f.written) {
    out.flags |= protocol::kFlagNoForceYet;
  } else {
    out.fx_N = f.force_N.x();
    out.fy_N = f.force_N.y();
    out.fz_N = f.force_N.z();
  }
  send(out);
}

void UdpDevice::send(const protocol::ForcePacket& packet) noexcept {
  const protocol::ForceBytes bytes = protocol::encode(packet);
  const ssize_t n = sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                           reinterpret_cast<const sockaddr*>(&peer_), sizeof(peer_));
  if (n == static_cast<ssize_t>(bytes.size())) {
    sent_.fetch_add(1, std::memory_order_relaxed);
  } else {
    send_errors_.fetch_add(1, std::memory_order_relaxed);
  }
}

void UdpDevice::check_timeouts(std::int64_t now_ns) noexcept {
  if (timed_out_.load(std::memory_order_relaxed)) return;
  const std::int64_t last = last_packet_ns_.load(std::memory_order_relaxed);
  const std::int64_t start = start_ns_.load(std::memory_order_relaxed);
  const bool silent = last != 0 && now_ns - last > params_.timeout_ns;
  const bool never = last == 0 && now_ns - start > params_.start_timeout_ns;
  if (silent || never) timed_out_.store(true, std::memory_order_release);
}

}  // namespace hb::haptics
