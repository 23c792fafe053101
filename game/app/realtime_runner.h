#pragma once
// The real-time runner (`hapticboard run --realtime`): the same servo step,
// called at 1 kHz of wall-clock time by haptics::RealtimeLoop on its own
// thread. The servo thread owns the world; it hands each tick's output to a
// writer thread through a single-producer single-consumer ring, so file I/O
// and drawing never make it wait. Design: docs/realtime.md.

#include <string>

#include <functional>
#include "game/app/batch_runner.h"

#include "haptics/realtime_loop.h"

namespace hb::game::app {

struct RealtimeStats {
  haptics::TimingReport timing;
  haptics::SchedulingGranted scheduling;
  // tick outputs the writer could not take in time (never under normal load)
  std::uint64_t ring_dropped = 0;
  // servo stalls beyond the watchdog's bound (each zeroed the device's force)
  std::int64_t watchdog_fires = 0;
  // the cores every thread but the servo runs on ("0"); see keep_off_servo_core
  std::string other_cpus;
  std::string reason;  // why a failed run ended
};

// what the runner may ask of a real device; both empty for a simulated one
struct DeviceHooks {
  // polled each tick (no system call)
  std::function<bool()> timed_out;
  // called by the watchdog's thread when the servo thread stalls
  std::function<void()> hold_zero_force;
};

// Keeps the calling thread, and every thread and process it makes from now on,
// off the servo's core (docs/realtime.md, "Threads"). Call it before anything
// of the run starts a thread: the renderer's OSMesa context (llvmpipe's raster
// threads), ffmpeg and the sink's pipe writer, the device's I/O thread, the log
// writer, the watchdog. Prints one line when the system refuses; returns the
// cores left to them ("0" on two cores).
std::string keep_off_servo_core();

RunStats run_realtime(const ServoParams& params, ServoState& state, const DeviceIo& io,
                      const RunLimits& limits, const RunOutputs& outputs, const DeviceHooks& device,
                      RealtimeStats& rt);

}  // namespace hb::game::app
