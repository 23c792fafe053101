#pragma once
// The batch runner: calls the servo step as fast as it can, in simulated
// time, and hands samples and events to the run's outputs. The real-time
// thread calls the same step; only the waiting differs.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "game/app/device_io.h"
#include "game/app/event_log.h"
#include "game/app/log_writer.h"
#include "game/app/player_trace.h"
#include "game/measures.h"
#include "game/servo.h"

namespace hb::game::app {

struct TrialRecord {
  int trial = 0;
  // a calibration (experiment I) or practice (experiment II) game
  bool calibration = false;
  double completion_time_s = 0.0;
  int faults = 0;
  std::vector<int> target_order;
  Message message = Message::kNone;
  int role_exchanges = 0;
  // ticks in S1..S4 per axis (x, z), as seconds
  std::array<std::array<double, 4>, 2> time_in_state_s{};
  // share of the trial's time in which the human's control level exceeded the robot's
  double human_control_share = 0.0;
  // every measure of the trial (game/measures.h, docs/measures.md)
  TrialMeasures measures;
};

// what a trial's ticks add up to, kept by the runner between trial ends
struct TrialTally {
  std::array<std::array<std::int64_t, 4>, 2> state_ticks{};
  std::int64_t ticks = 0;
  std::int64_t human_leads_ticks = 0;
  int role_exchanges = 0;
};

void tally_tick(const Sample& s, TrialTally& tally) noexcept;

// kFailure: a NaN or Inf in the force, a device that stopped sending, or a
// stylus out of input (a replayed log shorter than the run)
enum class RunEnd { kTrials, kDuration, kMaxTime, kInterrupted, kFailure };

const char* to_string(RunEnd end) noexcept;

struct RunStats {
  std::int64_t ticks = 0;
  // the largest force rendered to the hand, |-F_HIP| (N)
  double max_render_force_N = 0.0;
  std::int64_t bad_numbers = 0;
  RunEnd end = RunEnd::kDuration;
  std::vector<TrialRecord> trials;
  Sample last;
};

class VideoOutput;

struct RunOutputs {
  LogWriter* log = nullptr;
  EventLog* events = nullptr;
  VideoOutput* video = nullptr;
  // the simulated player's decisions, a row a tick (batch runs only: the
  // player's state is read on the thread that steps it)
  PlayerTrace* trace = nullptr;
  // the force statistics of every tick's F_HIP (an experiment's practice
  // game, whose statistics seed later thresholds; docs/experiments.md)
  haptics::ForceCalibration* force_statistics = nullptr;
  // called with each trial's record as the trial ends, on the thread that
  // writes the outputs (never the real-time servo thread): an experiment in
  // real time keeps each trial on the disk as it is played
  std::function<void(const TrialRecord&)> trial_done = {};
};

struct RunLimits {
  // the run ends after this many ticks at most
  std::int64_t max_ticks = 0;
  // ending at max_ticks is a failure (the trials asked for are not done)
  bool max_ticks_is_failure = false;
};

RunStats run_batch(const ServoParams& params, ServoState& state, const DeviceIo& io,
                   const RunLimits& limits, const RunOutputs& outputs);

// what a run's outputs do with one tick: the log row, the events, the trial
// records and the video frame; shared by the batch and real-time runners
class TickConsumer {
 public:
  TickConsumer(const ServoParams& params, const RunOutputs& outputs, RunStats& stats)
      : params_(params),
        outputs_(outputs),
        stats_(stats),
        measurer_(make_measures_params(params.rules, params.model.negotiation.dt_s)) {}
  void consume(std::int64_t tick, const TickOutput& out);
  // a run that fails records why in its events before it ends
  void note_failure(double t_s, const std::string& reason);

 private:
  const ServoParams& params_;
  RunOutputs outputs_;
  RunStats& stats_;
  TrialTally tally_;
  TrialMeasurer measurer_;
};

}  // namespace hb::game::app
