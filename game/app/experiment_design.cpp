#include "game/app/experiment_design.h"

namespace hb::game::app {
namespace {

using GC = GuidanceCondition;

// the 6 permutations of three conditions, in lexicographic order of their
// indices into the design's list
constexpr std::array<std::array<int, 3>, 6> kPermutations{
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

std::array<GC, 3> design_conditions(Design d) {
  if (d == Design::kExp1) return {GC::kNoGuidance, GC::kEqualControl, GC::kRoleExchange};
  return {GC::kEqualControl, GC::kRoleExchange, GC::kVisuoHapticCues};
}

bool exchanges(GC c) {
  return c == GC::kRoleExchange || c == GC::kVisuoHapticCues;
}

// one exp1 session: three blocks of 5 games (RE's each with its own
// calibration game, which the run plays first)
void exp1_session(GC c, bool first, std::vector<Block>& out) {
  for (int b = 0; b < kExp1Games / kExp1BlockGames; ++b) {
    Block k;
    k.condition = c;
    k.trials = kExp1BlockGames;
    k.first_trial = 1 + b * kExp1BlockGames;
    // RE's calibration games take an order each, as in one run of 18 games
    k.first_order = b * (kExp1BlockGames + (c == GC::kRoleExchange ? 1 : 0));
    if (b > 0) {
      k.break_before_s = kExp1BlockBreak_s;
      k.break_reason = "after the " + std::to_string(b * kExp1BlockGames) + "th game (L310)";
    } else if (!first) {
      k.break_before_s = kExp1SessionBreak_s;
      k.break_reason = "between sessions, at least three days (L308)";
    }
    out.push_back(k);
  }
}

void exp2_blocks(const std::array<GC, 3>& order, std::vector<Block>& out) {
  Block practice;
  practice.phase = Phase::kPractice;
  practice.condition = GC::kNoGuidance;
  practice.collects_practice = true;
  out.push_back(practice);
  for (const GC c : order) {
    Block k;
    k.condition = c;
    k.trials = kExp2Trials;
    k.seeded_by_practice = exchanges(c);
    k.break_before_s = kExp2ConditionBreak_s;
    k.break_reason = "between conditions (L542)";
    out.push_back(k);
  }
  for (std::size_t i = 0; i < order.size(); ++i) {
    Block k;
    k.phase = Phase::kPostEvaluation;
    k.condition = order[i];
    k.first_trial = kExp2Trials + 1;
    k.first_order = kExp2Trials;
    k.seeded_by_practice = exchanges(order[i]);
    if (i == 0) {
      k.break_before_s = kExp2PostBreak_s;
      k.break_reason = "before the post-evaluation (L542)";
    }
    out.push_back(k);
  }
}

}  // namespace

std::optional<Design> parse_design(const std::string& name) noexcept {
  if (name == "exp1") return Design::kExp1;
  if (name == "exp2") return Design::kExp2;
  return std::nullopt;
}

const char* to_string(Design d) noexcept {
  return d == Design::kExp1 ? "exp1" : "exp2";
}

const char* to_string(Phase p) noexcept {
  switch (p) {
    case Phase::kPractice:
      return "practice";
    case Phase::kEvaluation:
      return "evaluation";
    case Phase::kPostEvaluation:
      return "post";
  }
  return "";
}

std::array<GuidanceCondition, 3> condition_order(Design design, int subject) noexcept {
  const std::array<GC, 3> c = design_conditions(design);
  const auto& p = kPermutations[static_cast<std::size_t>((subject - 1) % 6)];
  return {c[static_cast<std::size_t>(p[0])], c[static_cast<std::size_t>(p[1])],
          c[static_cast<std::size_t>(p[2])]};
}

ParticipantPlan plan_participant(Design design, int subject) {
  ParticipantPlan plan;
  plan.subject = subject;
  plan.design = design;
  plan.order = condition_order(design, subject);
  for (const GC c : plan.order) {
    if (!plan.order_label.empty()) plan.order_label += "-";
    plan.order_label += to_string(c);
  }
  if (design == Design::kExp1) {
    for (std::size_t i = 0; i < plan.order.size(); ++i)
      exp1_session(plan.order[i], i == 0, plan.blocks);
  } else {
    exp2_blocks(plan.order, plan.blocks);
  }
  return plan;
}

}  // namespace hb::game::app
