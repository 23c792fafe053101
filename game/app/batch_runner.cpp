#include "game/app/batch_runner.h"

#include <algorithm>

#include "game/app/interrupt.h"
#include "game/app/video_output.h"
#include "game/frame_state.h"

namespace hb::game::app {
namespace {

TrialRecord close_trial(const ServoParams& params, const Event& end, TrialTally& tally) {
  const auto& orders = params.rules.orders;
  TrialRecord r;
  r.trial = end.trial;
  r.calibration = is_calibration_game(params.condition, end.trial);
  r.completion_time_s = end.completion_time_s;
  r.faults = end.count;
  r.target_order = orders[static_cast<std::size_t>(end.trial - 1) % orders.size()];
  r.role_exchanges = tally.role_exchanges;
  const double dt = params.model.negotiation.dt_s;
  for (std::size_t axis = 0; axis < 2; ++axis) {
    for (std::size_t st = 0; st < 4; ++st) {
      r.time_in_state_s[axis][st] = static_cast<double>(tally.state_ticks[axis][st]) * dt;
    }
  }
  r.human_control_share = tally.ticks > 0 ? static_cast<double>(tally.human_leads_ticks) /
                                                static_cast<double>(tally.ticks)
                                          : 0.0;
  tally = TrialTally{};
  return r;
}

// trial records are built from the trial_end and message events
void record(const ServoParams& params, const Event& e, std::vector<TrialRecord>& trials,
            TrialTally& tally) {
  if (e.type == EventType::kTrialEnd) {
    trials.push_back(close_trial(params, e, tally));
  } else if (e.type == EventType::kMessage && !trials.empty()) {
    trials.back().message = e.message;
  } else if (e.type == EventType::kRoleExchange) {
    ++tally.role_exchanges;
  }
}

}  // namespace

void tally_tick(const Sample& s, TrialTally& tally) noexcept {
  for (std::size_t axis = 0; axis < 2; ++axis) {
    const int st = s.roles.state[axis];
    if (st >= 1 && st <= 4) ++tally.state_ticks[axis][static_cast<std::size_t>(st - 1)];
  }
  ++tally.ticks;
  if (s.roles.icon_human > s.roles.icon_robot) ++tally.human_leads_ticks;
}

const char* to_string(RunEnd end) noexcept {
  switch (end) {
    case RunEnd::kTrials:
      return "trials";
    case RunEnd::kDuration:
      return "duration";
    case RunEnd::kMaxTime:
      return "max_time";
    case RunEnd::kInterrupted:
      return "interrupted";
    case RunEnd::kFailure:
      return "failure";
  }
  return "";
}

void TickConsumer::consume(std::int64_t tick, const TickOutput& out) {
  const std::size_t trials_before = stats_.trials.size();
  if (outputs_.log != nullptr) outputs_.log->write(out.sample);
  if (outputs_.trace != nullptr) outputs_.trace->write(out.sample.t_s);
  if (outputs_.force_statistics != nullptr)
    haptics::calibration_add(*outputs_.force_statistics, out.sample.f_hip_N);
  tally_tick(out.sample, tally_);
  measurer_.add_sample(out.sample);
  for (int e = 0; e < out.event_count; ++e) {
    const Event& event = out.events[static_cast<std::size_t>(e)];
    if (outputs_.events != nullptr) outputs_.events->write(event);
    if (outputs_.video != nullptr && event.type == EventType::kMessage) {
      outputs_.video->on_message(event.t_s, to_string(event.message));
    }
    record(params_, event, stats_.trials, tally_);
    if (measurer_.add_event(event, out.sample)) stats_.trials.back().measures = measurer_.last();
  }
  // the trial's message is an event of its last tick: the record is whole now
  if (outputs_.trial_done && stats_.trials.size() > trials_before)
    outputs_.trial_done(stats_.trials.back());
  if (outputs_.video != nullptr && outputs_.video->wants(tick)) {
    outputs_.video->on_tick(tick, frame_state_of(out.sample));
  }
  stats_.max_render_force_N = std::max(stats_.max_render_force_N, out.sample.f_hip_N.norm());
  stats_.last = out.sample;
  ++stats_.ticks;
}

void TickConsumer::note_failure(double t_s, const std::string& reason) {
  if (outputs_.events != nullptr)
    outputs_.events->write({{"t", t_s}, {"type", "failure"}, {"reason", reason}});
}

RunStats run_batch(const ServoParams& params, ServoState& state, const DeviceIo& io,
                   const RunLimits& limits, const RunOutputs& outputs) {
  RunStats stats;
  stats.end = limits.max_ticks_is_failure ? RunEnd::kMaxTime : RunEnd::kDuration;
  TickConsumer consumer(params, outputs, stats);
  for (std::int64_t i = 0; i < limits.max_ticks; ++i) {
    if (const char* why = input_missing(io, state.tick); *why != '\0') {
      consumer.note_failure(tick_time_s(state.tick, params.model.negotiation.dt_s), why);
      stats.end = RunEnd::kFailure;
      break;
    }
    const TickOutput out = play_tick(params, state, io);
    consumer.consume(i, out);
    if (out.finished) {
      stats.end = RunEnd::kTrials;
      break;
    }
    if (interrupted()) {
      stats.end = RunEnd::kInterrupted;
      break;
    }
    // a NaN or Inf gave zero force this tick (the negotiation step); the run ends
    if (state.negotiation.bad_numbers > 0) {
      consumer.note_failure(out.sample.t_s, "a NaN or Inf in the force");
      stats.end = RunEnd::kFailure;
      break;
    }
  }
  stats.bad_numbers = state.negotiation.bad_numbers;
  return stats;
}

}  // namespace hb::game::app
