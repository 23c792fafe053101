#include "game/app/event_log.h"

namespace hb::game::app {

namespace {

// S1..S4 (appended: GCC 12 warns falsely on "S" + std::string)
std::string state_name(int state) {
  return std::string("S").append(std::to_string(state));
}

}  // namespace

nlohmann::json event_json(const Event& e) {
  nlohmann::json j;
  j["t"] = e.t_s;
  j["type"] = to_string(e.type);
  j["trial"] = e.trial;
  const auto at_ball = [&] {
    j["x"] = e.ball_u.x();
    j["z"] = e.ball_u.y();
  };
  switch (e.type) {
    case EventType::kTrialStart:
      break;
    case EventType::kTargetHit:
      j["target"] = e.target;
      at_ball();
      break;
    case EventType::kCountdownStart:
      j["target"] = e.target;
      j["counts"] = e.count;
      at_ball();
      break;
    case EventType::kCountdownReset:
      j["target"] = e.target;
      j["counts_left"] = e.count;
      at_ball();
      break;
    case EventType::kTargetCollected:
      j["target"] = e.target;
      j["collected"] = e.count;
      at_ball();
      break;
    case EventType::kFault:
      j["pit"] = e.pit;
      j["undone"] = e.count;
      at_ball();
      break;
    case EventType::kPitExit:
      j["pit"] = e.pit;
      at_ball();
      break;
    case EventType::kTrialEnd:
      j["completion_time_s"] = e.completion_time_s;
      j["faults"] = e.count;
      break;
    case EventType::kMessage:
      j["text"] = to_string(e.message);
      break;
    case EventType::kRoleExchange:
      j["axis"] = e.axis == 0 ? "x" : e.axis == 1 ? "z" : "xz";
      j["from"] = state_name(e.from);
      j["to"] = state_name(e.to);
      j["initiator"] = e.initiator == 1 ? "human_handover" : "human_takeover";
      at_ball();
      break;
    case EventType::kCalibration:
      j["tau_low_N"] = {e.tau_low_N.x(), e.tau_low_N.y()};
      j["tau_high_N"] = {e.tau_high_N.x(), e.tau_high_N.y()};
      j["block"] = e.count;
      break;
  }
  return j;
}

void EventLog::write(const Event& e) {
  write(event_json(e));
}

void EventLog::write(const nlohmann::json& object) {
  file_.write(object.dump() + "\n");
}

}  // namespace hb::game::app
