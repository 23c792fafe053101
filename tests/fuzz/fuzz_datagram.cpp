// The UDP datagram decoder (haptics/device_protocol.h) and the judge of the
// positions it decodes (haptics/udp_device.h in_workspace): any bytes, any
// length. A datagram that decodes must encode back to the same bytes (the
// reserved word of a force packet aside); a position the judge accepts must
// be finite and map to a finite point of the board.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <span>

#include "haptics/device_protocol.h"
#include "haptics/udp_device.h"

namespace pr = hb::haptics::protocol;

namespace {

// the force packet's last four bytes are reserved: encode writes zero there
constexpr std::size_t kForceCompared_bytes = pr::kForcePacket_bytes - 4;

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::byte> in(reinterpret_cast<const std::byte*>(data), size);
  if (const auto p = pr::decode_position(in)) {
    if (size != pr::kPositionPacket_bytes) fail("a position packet of the wrong size decoded");
    const pr::PositionBytes back = pr::encode(*p);
    if (std::memcmp(back.data(), data, back.size()) != 0) fail("position packet round trip");
    static const hb::haptics::WorkspaceMapping mapping =
        hb::haptics::make_workspace_mapping(hb::haptics::DeviceLimits{}, 80.0, 80.0);
    const Eigen::Vector3d device_mm{p->x_mm, p->y_mm, p->z_mm};
    if (hb::haptics::in_workspace(mapping, device_mm)) {
      if (!device_mm.allFinite()) fail("in_workspace accepted a non-finite position");
      if (!hb::haptics::device_to_board_u(mapping, device_mm).allFinite())
        fail("an accepted position maps off every board");
    }
  }
  if (const auto f = pr::decode_force(in)) {
    if (size != pr::kForcePacket_bytes) fail("a force packet of the wrong size decoded");
    const pr::ForceBytes back = pr::encode(*f);
    if (std::memcmp(back.data(), data, kForceCompared_bytes) != 0) fail("force packet round trip");
  }
  return 0;
}
