#pragma once
// The device a run plays on, and the run on it: a scripted, replayed or
// simulated stylus, or a real device on the network (udp:PORT), in simulated
// time or in real time. Shared by `hapticboard run` and `hapticboard
// experiment`, so that a study with a person plays each block exactly as a
// run with a person does.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "game/app/batch_runner.h"
#include "game/app/realtime_runner.h"
#include "game/app/run_setup.h"
#include "haptics/udp_device.h"

namespace hb::game::app {

// the stylus of a run; the servo step limits and ramps its force
struct Device {
  OwnedStylus owned;
  haptics::UdpDevice* udp = nullptr;
  std::optional<haptics::UdpDeviceCounters> counters;  // after the run, of a udp device
  DeviceIo io() const { return owned.io(); }
};

bool is_udp_stylus(const std::string& stylus) noexcept;

// the stylus named by `choices.stylus`, a udp:PORT device listening on
// `bind`; throws InputError naming --stylus
Device make_device(const RunChoices& choices, const std::string& bind, const ServoParams& params);

// the force limit is the device's own; the start ramp protects a hand on a
// real device (or in real time), while a simulated hand in simulated time
// would only run away from an unfelt spring during it (docs/realtime.md)
void apply_device_safety(ServoParams& params, const Device& device, bool realtime);

// plays the run on the device, in real time or as fast as it goes; a udp
// device must send its first packet within 10 s (else std::runtime_error)
RunStats play_on_device(const RunSetup& setup, ServoState& state, Device& device, bool realtime,
                        const RunLimits& limits, const RunOutputs& outputs, RealtimeStats& rt);

// the summary's "realtime" object: the timing of the loop, and what a udp
// device received and dropped (docs/device-protocol.md)
nlohmann::json realtime_json(const RealtimeStats& rt, const Device& device);

}  // namespace hb::game::app
