#pragma once
// The guidance conditions (NG, EC, RE, VHC) of both versions: which role
// policy runs, whether the cues play, and when calibration or practice
// games come (thesis L296-318, L521-533; choices in docs/conditions.md).

#include <optional>
#include <string>

#include "game/model_params.h"
#include "game/role_tables.h"
#include "haptics/cues.h"
#include "haptics/role_exchange.h"

namespace hb::game {

struct ConditionChoices {
  GuidanceCondition condition = GuidanceCondition::kEqualControl;
  // --thresholds LOW,HIGH (N): fixed for the run, no calibration
  std::optional<std::pair<double, double>> thresholds;
  // --practice: one no-guidance game first (modified; seeds the thresholds)
  bool practice = false;
  std::uint64_t seed = 1;
};

struct ConditionParams {
  GuidanceCondition condition = GuidanceCondition::kEqualControl;
  // default: the constant policy of equal control, whose stiffness is the
  // model's (so a bare ServoParams behaves as the foundation did)
  haptics::RoleModel roles = haptics::compile_role_model(
      role_params(GameVersion::kModified, GuidanceCondition::kEqualControl));
  haptics::CueModel cues = haptics::compile_cue_model(haptics::CueParams{});
  bool cues_on = false;
  // experiment I: a calibration game under NG opens every block of this many
  // games plus one (L312-318: 1 + 5); 0 for none
  int block_games = 0;
  // a practice game under NG comes first (modified, L533)
  bool practice_first = false;
  // the end of a calibration or practice game sets the thresholds; false
  // under --thresholds, which fixes them for the whole run (a practice game
  // is still played, for familiarisation, but teaches nothing)
  bool calibrates = true;
  // the no-guidance stiffness of calibration and practice games
  haptics::Stiffness no_guidance;
};

GuidanceCondition parse_condition(const std::string& name);
const char* to_string(GuidanceCondition c) noexcept;

// the condition's policy, cues and schedule, built after the config is
// applied: the role model is the one home of K_HN and K_CN, and under NG and
// EC a config's stiffness.* replaces its constant stiffness; throws
// InputError on a bad combination
ConditionParams make_condition(const ConditionChoices& choices, const ModelParams& model);

// a config's stiffness.* applies under NG and EC, one value for both axes;
// under RE and VHC (whose role tables set the stiffness) or with x != z it is
// refused: InputError naming `source` and the key (after `prefix`, "config."
// in a scenario)
void check_stiffness_override(const ModelParams& model, GuidanceCondition condition,
                              const std::string& source, const std::string& prefix = "");

// how many games a run of `trials` trials plays, calibration and practice included
int games_for_trials(const ConditionParams& c, int trials) noexcept;

// whether game `game` (1-based) is a calibration or practice game
bool is_calibration_game(const ConditionParams& c, int game) noexcept;

}  // namespace hb::game
