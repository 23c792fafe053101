#include "game/condition.h"

#include <stdexcept>

#include "game/input_error.h"

namespace hb::game {
namespace {

// thesis L312: a calibration game before each block of 5 games
constexpr int kGamesPerBlock = 5;

haptics::Stiffness stiffness_of(const haptics::StiffnessPair& p) {
  return {Eigen::Vector2d::Constant(p.k_hn_N_per_u), Eigen::Vector2d::Constant(p.k_cn_N_per_u)};
}

// VHC on the original game was not run in the thesis; it is RE of
// experiment I with the cues of experiment II (docs/conditions.md)
haptics::RoleParams role_params_for(GameVersion v, GuidanceCondition c) {
  if (v == GameVersion::kOriginal && c == GuidanceCondition::kVisuoHapticCues) {
    return role_params(v, GuidanceCondition::kRoleExchange);
  }
  return role_params(v, c);
}

}  // namespace

GuidanceCondition parse_condition(const std::string& name) {
  if (name == "NG") return GuidanceCondition::kNoGuidance;
  if (name == "EC") return GuidanceCondition::kEqualControl;
  if (name == "RE") return GuidanceCondition::kRoleExchange;
  if (name == "VHC") return GuidanceCondition::kVisuoHapticCues;
  throw InputError("", 0, "--condition", "expected NG, EC, RE or VHC, got " + quote(name));
}

const char* to_string(GuidanceCondition c) noexcept {
  switch (c) {
    case GuidanceCondition::kNoGuidance:
      return "NG";
    case GuidanceCondition::kEqualControl:
      return "EC";
    case GuidanceCondition::kRoleExchange:
      return "RE";
    case GuidanceCondition::kVisuoHapticCues:
      return "VHC";
  }
  return "";
}

void check_stiffness_override(const ModelParams& model, GuidanceCondition condition,
                              const std::string& source, const std::string& prefix) {
  const std::pair<const char*, const std::optional<Eigen::Vector2d>*> keys[] = {
      {"stiffness.k_hn_N_per_u", &model.stiffness.k_hn_N_per_u},
      {"stiffness.k_cn_N_per_u", &model.stiffness.k_cn_N_per_u}};
  const bool exchanges = condition == GuidanceCondition::kRoleExchange ||
                         condition == GuidanceCondition::kVisuoHapticCues;
  for (const auto& [key, value] : keys) {
    if (!*value) continue;
    if (exchanges) {
      throw InputError(source, 0, prefix + key,
                       "applies under NG and EC only: RE and VHC take K_HN and K_CN from their "
                       "role tables (docs/roles.md)");
    }
    if ((**value).x() != (**value).y()) {
      throw InputError(source, 0, prefix + key,
                       "one value for both axes: a condition's stiffness is the same on x and z");
    }
  }
}

ConditionParams make_condition(const ConditionChoices& ch, const ModelParams& model) {
  const GameVersion v = model.version;
  ConditionParams c;
  c.condition = ch.condition;
  haptics::RoleParams rp = role_params_for(v, ch.condition);
  c.no_guidance = stiffness_of(role_params(v, GuidanceCondition::kNoGuidance).human_end);
  const bool exchanges = rp.policy == haptics::PolicyKind::kFsm;
  check_stiffness_override(model, ch.condition, "");
  // NG and EC hold one stiffness: both ends of the constant policy
  if (const auto& k = model.stiffness.k_hn_N_per_u) {
    rp.human_end.k_hn_N_per_u = rp.robot_end.k_hn_N_per_u = k->x();
  }
  if (const auto& k = model.stiffness.k_cn_N_per_u) {
    rp.human_end.k_cn_N_per_u = rp.robot_end.k_cn_N_per_u = k->x();
  }
  if (ch.thresholds) {
    if (!exchanges) throw InputError("", 0, "--thresholds", "only RE and VHC exchange roles");
    // the one check of the range (ranges::kFixedThreshold_N) and the order
    const auto [low, high] = *ch.thresholds;
    if (low > high || !within(low, ranges::kFixedThreshold_N) ||
        !within(high, ranges::kFixedThreshold_N)) {
      throw InputError("", 0, "--thresholds", "expected 0 <= LOW <= HIGH <= 8.5 N");
    }
    haptics::fix_thresholds(rp, ch.thresholds->first, ch.thresholds->second);
  }
  c.block_games =
      exchanges && !ch.thresholds && v == GameVersion::kOriginal ? kGamesPerBlock + 1 : 0;
  c.practice_first = ch.practice && v == GameVersion::kModified;
  c.calibrates = !ch.thresholds;
  haptics::CueParams cp;
  cp.seed = ch.seed ^ 0x637565ull;  // "cue": the tremor has its own stream
  try {
    c.roles = haptics::compile_role_model(rp);
    c.cues = haptics::compile_cue_model(cp);
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, "--condition", e.what());
  }
  c.cues_on = ch.condition == GuidanceCondition::kVisuoHapticCues;
  return c;
}

int games_for_trials(const ConditionParams& c, int trials) noexcept {
  if (trials <= 0) return trials;
  if (c.block_games > 0) return trials + (trials + kGamesPerBlock - 1) / kGamesPerBlock;
  return trials + (c.practice_first ? 1 : 0);
}

bool is_calibration_game(const ConditionParams& c, int game) noexcept {
  if (c.block_games > 0) return (game - 1) % c.block_games == 0;
  return c.practice_first && game == 1;
}

}  // namespace hb::game
