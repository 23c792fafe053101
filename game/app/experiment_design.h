#pragma once
// The thesis's study protocols as plain schedules: for one participant, the
// runs ("blocks") of the servo in the order they are played, each with its
// condition, its trials, the break before it, and the order of the
// conditions the participant was given. Pure: no I/O, no clock; the
// experiment command plays the schedule (docs/experiments.md).
//
// exp1 (thesis L308-318): NG, EC and RE sessions in a mixed order, 15 games
// each in blocks of 5 with breaks after the 5th and 10th game; under RE an NG
// calibration game opens each block (18 games).
// exp2 (L531-542, Figure 3.19): a practice game without assistance, then EC,
// RE and VHC in one of the 6 permutations, 5 trials each, a 1-minute break
// between conditions, then a post-evaluation of one trial per condition in
// the same order.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "game/condition.h"

namespace hb::game::app {

enum class Design { kExp1, kExp2 };

std::optional<Design> parse_design(const std::string& name) noexcept;
const char* to_string(Design d) noexcept;

enum class Phase { kPractice, kEvaluation, kPostEvaluation };
const char* to_string(Phase p) noexcept;

// thesis L310: breaks after the 5th and 10th game (their length is not given:
// a project choice, docs/experiments.md)
inline constexpr double kExp1BlockBreak_s = 120.0;
// thesis L308: at least three days between sessions (simulated: a record)
inline constexpr double kExp1SessionBreak_s = 3.0 * 24.0 * 3600.0;
// thesis L542: a 1-minute break between conditions
inline constexpr double kExp2ConditionBreak_s = 60.0;
// thesis L542: "another break" before the post-evaluation; its length is a choice
inline constexpr double kExp2PostBreak_s = 60.0;
// thesis L310: 15 games per session in blocks of 5
inline constexpr int kExp1Games = 15;
inline constexpr int kExp1BlockGames = 5;
// thesis L542: 5 trials per condition, one in the post-evaluation
inline constexpr int kExp2Trials = 5;

struct Block {
  Phase phase = Phase::kEvaluation;
  GuidanceCondition condition = GuidanceCondition::kEqualControl;
  // trials counted for the condition (a calibration game is extra)
  int trials = 1;
  // the condition's trial number of the block's first trial (1-based)
  int first_trial = 1;
  // the level's target orders start at this trial index (0-based), so that
  // successive blocks of one condition play successive orders
  int first_order = 0;
  // exp2: the practice game's force statistics seed this block's
  // thresholds (RE, VHC); the practice block collects them
  bool seeded_by_practice = false;
  bool collects_practice = false;
  // the break before the block starts, and why (0 s: none)
  double break_before_s = 0.0;
  std::string break_reason;
};

struct ParticipantPlan {
  int subject = 1;  // 1-based
  Design design = Design::kExp2;
  // the guidance conditions in the order given, e.g. "RE-NG-EC"
  std::array<GuidanceCondition, 3> order{};
  std::string order_label;
  std::vector<Block> blocks;
};

// the order of the conditions for a subject: the 6 permutations taken in turn
// (subject 1 the first), so that every permutation has the same number of
// subjects when the count is a multiple of 6 (L533: 5 subjects in each)
std::array<GuidanceCondition, 3> condition_order(Design design, int subject) noexcept;

ParticipantPlan plan_participant(Design design, int subject);

}  // namespace hb::game::app
