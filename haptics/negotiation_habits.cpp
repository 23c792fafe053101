#include "haptics/negotiation_habits.h"

namespace hb::haptics {

namespace {

// choice: after a fight that brought nothing a person gives way only while
// it believes, more than not, that the partner may know better
constexpr double kGiveWayTrust = 0.5;

}  // namespace

void learn_trust(const HabitParams& p, HabitState& s, bool relieved) noexcept {
  s.trust += p.trust_learning * ((relieved ? 1.0 : 0.0) - s.trust);
}

void begin_approach(const HabitParams& p, HabitState& s, bool fell) noexcept {
  const bool relaxing = s.relaxed_here && !s.relax_failed;
  const bool giving_way = s.giving_way_ticks > 0;
  if (fell) {
    // the partner it relied on let the fault happen
    if (relaxing || giving_way) learn_trust(p, s, false);
  } else {
    if (relaxing) learn_trust(p, s, true);
    // a giving way cut short by the partner moving the ball on: it showed a
    // partner that took the lead (cut short before anything moved, it showed
    // nothing yet)
    if (giving_way && s.partner_moved) learn_trust(p, s, true);
  }
  s.relaxed_here = false;
  s.relax_failed = false;
  s.relaxed_ticks = 0;
  s.unhappy_ticks = 0;
  s.giving_way_ticks = 0;
}

bool giving_way(const HabitParams& p, HabitState& s, bool partner_moving) noexcept {
  if (s.giving_way_ticks <= 0) return false;
  s.partner_moved = s.partner_moved || partner_moving;
  if (!partner_moving) --s.giving_way_ticks;
  // what giving way showed: a partner that took the lead, or nobody
  if (s.giving_way_ticks == 0) learn_trust(p, s, s.partner_moved);
  return true;
}

Stance lead(const HabitParams& p, HabitState& s, bool strategic, bool satisfied) noexcept {
  s.unhappy_ticks = satisfied ? 0 : s.unhappy_ticks + 1;
  if (s.unhappy_ticks > p.fight_patience_ticks) {
    s.unhappy_ticks = 0;
    if (s.trust < kGiveWayTrust) return Stance::kSteer;  // it fights on
    s.giving_way_ticks = p.relax_patience_ticks;
    s.partner_moved = false;
    return Stance::kRelax;
  }
  const bool push = strategic && s.unhappy_ticks > p.reaction_ticks;
  return push ? Stance::kTakeOver : Stance::kSteer;
}

Stance relax(const HabitParams& p, HabitState& s, bool relieved, bool strategic,
             bool satisfied) noexcept {
  s.relaxed_here = true;
  s.relaxed_ticks = relieved ? 0 : s.relaxed_ticks + 1;
  if (s.relaxed_ticks > p.relax_patience_ticks && !s.relax_failed) {
    learn_trust(p, s, false);
    s.relaxed_here = false;
    s.relax_failed = true;
  }
  return s.relax_failed ? lead(p, s, strategic, satisfied) : Stance::kRelax;
}

}  // namespace hb::haptics
