#include "game/app/summary.h"

#include "game/app/atomic_file.h"

namespace hb::game::app {

nlohmann::json summary_json(const RunChoices& choices, const RunSetup& setup,
                            const RunStats& stats) {
  nlohmann::json s;
  s["game"] = to_string(setup.level.version);
  s["level"] = setup.level.name;
  s["level_file"] = setup.level.source;
  s["condition"] = to_string(setup.params.condition.condition);
  s["seed"] = choices.seed;
  s["ended"] = to_string(stats.end);
  s["simulated_s"] = static_cast<double>(stats.ticks) * setup.params.model.negotiation.dt_s;
  // the largest |F_HIP| of the run: the device range check of L222 (0-4 N)
  s["max_force_felt_N"] = stats.max_render_force_N;
  s["trials"] = nlohmann::json::array();
  for (const TrialRecord& t : stats.trials) {
    nlohmann::json r;
    r["trial"] = t.trial;
    r["completion_time_s"] = t.completion_time_s;
    r["faults"] = t.faults;
    r["target_order"] = t.target_order;
    r["message"] = to_string(t.message);
    r["calibration"] = t.calibration;
    r["role_exchanges"] = t.role_exchanges;
    for (std::size_t axis = 0; axis < 2; ++axis) {
      nlohmann::json states;
      for (std::size_t st = 0; st < 4; ++st) {
        states[std::string("S").append(std::to_string(st + 1))] = t.time_in_state_s[axis][st];
      }
      r["time_in_state_s"][axis == 0 ? "x" : "z"] = states;
    }
    r["human_control_share"] = t.human_control_share;
    s["trials"].push_back(r);
  }
  return s;
}

void write_summary(AtomicFile& file, const nlohmann::json& summary) {
  file.write(summary.dump(2) + "\n");
  file.commit();
}

}  // namespace hb::game::app
