#include "game/app/summary.h"

#include "game/app/atomic_file.h"
#include "game/app/measures_json.h"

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
  for (const TrialRecord& t : stats.trials) s["trials"].push_back(trial_json(t));
  return s;
}

void write_summary(AtomicFile& file, const nlohmann::json& summary) {
  file.write(summary.dump(2) + "\n");
  file.commit();
}

}  // namespace hb::game::app
