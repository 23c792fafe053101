#include "game/role_tables.h"

#include <stdexcept>

namespace hb::game {
namespace {

using haptics::FsmLayout;
using haptics::PolicyKind;
using haptics::RoleParams;
using haptics::RoleState;
using haptics::ThresholdMode;

// NG and EC: a constant policy in S1 (the human alone) or S3 (equal control)
RoleParams constant_params(bool original, bool ng) {
  const StiffnessPair k = ng ? (original ? kNoGuidanceOriginal : kNoGuidanceModified)
                             : (original ? kEqualControlOriginal : kEqualControlModified);
  RoleParams p;
  p.policy = PolicyKind::kConstant;
  p.human_end = k;
  p.robot_end = k;
  p.constant_state = ng ? RoleState::kS1 : RoleState::kS3;
  return p;
}

}  // namespace

RoleParams role_params(GameVersion game, GuidanceCondition condition) {
  const bool original = game == GameVersion::kOriginal;
  if (condition == GuidanceCondition::kNoGuidance ||
      condition == GuidanceCondition::kEqualControl) {
    return constant_params(original, condition == GuidanceCondition::kNoGuidance);
  }
  if (original && condition == GuidanceCondition::kVisuoHapticCues) {
    throw std::invalid_argument("role params: VHC exists only in the modified game (thesis L527)");
  }
  RoleParams p;
  p.policy = PolicyKind::kFsm;
  if (original) {
    // experiment I: an FSM per axis with fixed thresholds (L281, L312-318)
    p.layout = FsmLayout::kPerAxis;
    p.thresholds = ThresholdMode::kFixed;
    p.human_end = kHumanDominanceOriginal;
    p.robot_end = kEqualStateOriginal;
    p.window_fraction = kWindowFractionOriginal;
    p.transition_s = kTransitionOriginal_s;
    return p;
  }
  // experiment II: one FSM on |F| with adaptive thresholds (docs/roles.md)
  p.layout = FsmLayout::kNorm;
  p.thresholds = ThresholdMode::kAdaptive;
  p.human_end = kHumanControlModified;
  p.robot_end = kRobotControlModified;
  p.window_fraction = kWindowFractionModified;
  p.transition_s = kTransitionModified_s;
  return p;
}

}  // namespace hb::game
