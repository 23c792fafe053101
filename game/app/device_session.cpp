#include "game/app/device_session.h"

#include <chrono>
#include <exception>
#include <memory>
#include <stdexcept>

#include "game/app/option_values.h"
#include "game/input_error.h"

namespace hb::game::app {
namespace {

// risk: shorter jerks the hand when a run starts with the springs stretched;
// longer leaves the first second of a game weak (docs/realtime.md)
constexpr double kStartRamp_s = 1.0;

std::uint16_t udp_port(const std::string& spec) {
  return static_cast<std::uint16_t>(parse_whole(spec.substr(4), "--stylus udp:PORT", 1, 65535));
}

nlohmann::json timing_json(const RealtimeStats& rt) {
  const haptics::TimingReport& t = rt.timing;
  return {{"period_mean_us", t.period_mean_us},
          {"period_error_p50_us", t.period_error_p50_us},
          {"period_error_p99_us", t.period_error_p99_us},
          {"period_error_max_us", t.period_error_max_us},
          {"jitter_max_us", t.jitter_max_us},
          {"overruns", t.overruns},
          {"skipped_deadlines", t.skipped_deadlines},
          {"ticks", t.ticks},
          {"ring_dropped", rt.ring_dropped},
          {"fifo", rt.scheduling.fifo},
          {"priority", rt.scheduling.priority},
          {"cpu", rt.scheduling.cpu},
          {"other_cpus", rt.other_cpus},
          {"watchdog_fires", rt.watchdog_fires}};
}

nlohmann::json udp_json(const haptics::UdpDeviceCounters& c) {
  return {{"received", c.received},
          {"malformed", c.malformed},
          {"non_finite", c.non_finite},
          {"out_of_workspace", c.out_of_workspace},
          {"stale", c.stale},
          {"dropped", c.dropped()},
          {"lost", c.lost},
          {"sent", c.sent},
          {"send_errors", c.send_errors}};
}

}  // namespace

bool is_udp_stylus(const std::string& stylus) noexcept {
  return stylus.rfind("udp:", 0) == 0;
}

Device make_device(const RunChoices& choices, const std::string& bind, const ServoParams& params) {
  Device d;
  const ModelParams& m = params.model;
  if (!is_udp_stylus(choices.stylus)) {
    d.owned = make_stylus(choices, params);
    return d;
  }
  haptics::UdpDeviceParams up;
  up.port = udp_port(choices.stylus);
  up.bind_address = bind;
  up.mapping = haptics::make_workspace_mapping(up.limits, m.board.width_u, m.board.depth_u);
  try {
    auto udp = std::make_unique<haptics::UdpDevice>(up);
    d.udp = udp.get();
    d.owned.stylus = std::move(udp);
  } catch (const std::exception& e) {
    throw InputError("", 0, "--stylus", e.what());
  }
  return d;
}

void apply_device_safety(ServoParams& params, const Device& device, bool realtime) {
  const double ramp_s = realtime || device.udp != nullptr ? kStartRamp_s : 0.0;
  params.safety = haptics::make_force_safety_params(device.owned.stylus->limits(), ramp_s,
                                                    params.model.negotiation.dt_s);
}

RunStats play_on_device(const RunSetup& setup, ServoState& state, Device& d, bool realtime,
                        const RunLimits& limits, const RunOutputs& outputs, RealtimeStats& rt) {
  if (d.udp != nullptr) {
    d.udp->start();
    if (!d.udp->wait_for_first_packet(std::chrono::seconds(10))) {
      d.udp->stop();
      throw std::runtime_error("no packet from the device on port " +
                               std::to_string(d.udp->port()) + " within 10 s");
    }
  }
  if (!realtime) return run_batch(setup.params, state, d.io(), limits, outputs);
  haptics::UdpDevice* udp = d.udp;
  DeviceHooks hooks;
  if (udp != nullptr) {
    hooks.timed_out = [udp] { return udp->timed_out(); };
    hooks.hold_zero_force = [udp] { udp->hold_zero_force(); };
  }
  RunStats stats = run_realtime(setup.params, state, d.io(), limits, outputs, hooks, rt);
  if (udp != nullptr) {
    udp->stop();
    d.counters = udp->counters();
  }
  return stats;
}

nlohmann::json realtime_json(const RealtimeStats& rt, const Device& device) {
  nlohmann::json j = timing_json(rt);
  if (device.counters) j["udp"] = udp_json(*device.counters);
  return j;
}

}  // namespace hb::game::app
