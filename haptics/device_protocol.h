#pragma once
// The network device protocol (docs/device-protocol.md): fixed-size UDP
// datagrams, every field little-endian, doubles as IEEE-754 binary64 bit
// patterns. Encoding and decoding go byte by byte through shifts, never by
// casting a struct onto the buffer, so the layout is the documented one on
// any compiler and any host byte order.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace hb::haptics::protocol {

// "HBDP" read as a little-endian u32: the bytes on the wire are 'H' 'B' 'D' 'P'
inline constexpr std::uint32_t kMagic = 0x50444248u;
inline constexpr std::uint16_t kVersion = 1;

enum class Kind : std::uint16_t { kPosition = 1, kForce = 2 };

// device -> game, one per device servo cycle
struct PositionPacket {
  std::uint64_t sequence = 0;       // increases by one per packet; the game echoes it
  std::int64_t device_time_ns = 0;  // the device's own clock, any epoch
  double x_mm = 0.0;                // device frame: x right, y up, z toward the user
  double y_mm = 0.0;
  double z_mm = 0.0;
};
inline constexpr std::size_t kPositionPacket_bytes = 48;

// flags of a force packet
inline constexpr std::uint32_t kFlagNoForceYet = 1u << 0;  // the servo has not written a force
inline constexpr std::uint32_t kFlagSafetyHold = 1u << 1;  // zero force: watchdog, timeout or end

// game -> device, one per position packet received
struct ForcePacket {
  std::uint64_t sequence_echo = 0;  // the position packet the servo tick read
  std::int64_t tick = -1;           // the servo tick that computed the force (-1: none yet)
  double fx_N = 0.0;                // board frame = device frame: x right, y up, z toward the user
  double fy_N = 0.0;
  double fz_N = 0.0;
  std::uint32_t flags = 0;
};
inline constexpr std::size_t kForcePacket_bytes = 56;

using PositionBytes = std::array<std::byte, kPositionPacket_bytes>;
using ForceBytes = std::array<std::byte, kForcePacket_bytes>;

namespace detail {

template <typename U>
constexpr void put_le(std::span<std::byte> out, std::size_t at, U v) noexcept {
  for (std::size_t i = 0; i < sizeof(U); ++i) {
    out[at + i] = static_cast<std::byte>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xffu);
  }
}
template <typename U>
constexpr U get_le(std::span<const std::byte> in, std::size_t at) noexcept {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) {
    v |= static_cast<std::uint64_t>(in[at + i]) << (8 * i);
  }
  return static_cast<U>(v);
}
constexpr void put_f64(std::span<std::byte> out, std::size_t at, double d) noexcept {
  put_le(out, at, std::bit_cast<std::uint64_t>(d));
}
constexpr double get_f64(std::span<const std::byte> in, std::size_t at) noexcept {
  return std::bit_cast<double>(get_le<std::uint64_t>(in, at));
}
constexpr void put_header(std::span<std::byte> out, Kind kind) noexcept {
  put_le(out, 0, kMagic);
  put_le(out, 4, kVersion);
  put_le(out, 6, static_cast<std::uint16_t>(kind));
}
constexpr bool header_is(std::span<const std::byte> in, std::size_t size, Kind kind) noexcept {
  return in.size() == size && get_le<std::uint32_t>(in, 0) == kMagic &&
         get_le<std::uint16_t>(in, 4) == kVersion &&
         get_le<std::uint16_t>(in, 6) == static_cast<std::uint16_t>(kind);
}

}  // namespace detail

constexpr PositionBytes encode(const PositionPacket& p) noexcept {
  PositionBytes b{};
  detail::put_header(b, Kind::kPosition);
  detail::put_le(b, 8, p.sequence);
  detail::put_le(b, 16, static_cast<std::uint64_t>(p.device_time_ns));
  detail::put_f64(b, 24, p.x_mm);
  detail::put_f64(b, 32, p.y_mm);
  detail::put_f64(b, 40, p.z_mm);
  return b;
}

constexpr ForceBytes encode(const ForcePacket& p) noexcept {
  ForceBytes b{};
  detail::put_header(b, Kind::kForce);
  detail::put_le(b, 8, p.sequence_echo);
  detail::put_le(b, 16, static_cast<std::uint64_t>(p.tick));
  detail::put_f64(b, 24, p.fx_N);
  detail::put_f64(b, 32, p.fy_N);
  detail::put_f64(b, 40, p.fz_N);
  detail::put_le(b, 48, p.flags);
  detail::put_le(b, 52, std::uint32_t{0});  // reserved, zero
  return b;
}

// nullopt when the datagram has the wrong size, magic, version or kind. Only
// the framing is checked: x, y and z come back as sent, NaN, Inf and 1e308
// included, and the sequence unchecked; the receiver judges them
// (UdpDevice drops non-finite and out-of-workspace positions, in_workspace)
constexpr std::optional<PositionPacket> decode_position(std::span<const std::byte> in) noexcept {
  if (!detail::header_is(in, kPositionPacket_bytes, Kind::kPosition)) return std::nullopt;
  PositionPacket p;
  p.sequence = detail::get_le<std::uint64_t>(in, 8);
  p.device_time_ns = static_cast<std::int64_t>(detail::get_le<std::uint64_t>(in, 16));
  p.x_mm = detail::get_f64(in, 24);
  p.y_mm = detail::get_f64(in, 32);
  p.z_mm = detail::get_f64(in, 40);
  return p;
}

constexpr std::optional<ForcePacket> decode_force(std::span<const std::byte> in) noexcept {
  if (!detail::header_is(in, kForcePacket_bytes, Kind::kForce)) return std::nullopt;
  ForcePacket p;
  p.sequence_echo = detail::get_le<std::uint64_t>(in, 8);
  p.tick = static_cast<std::int64_t>(detail::get_le<std::uint64_t>(in, 16));
  p.fx_N = detail::get_f64(in, 24);
  p.fy_N = detail::get_f64(in, 32);
  p.fz_N = detail::get_f64(in, 40);
  p.flags = detail::get_le<std::uint32_t>(in, 48);
  return p;
}

}  // namespace hb::haptics::protocol
