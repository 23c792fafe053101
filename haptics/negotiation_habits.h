#pragma once
// How a person negotiates the lead with a partner, for any shared task (the
// board game's simulated player; later the table task's partner). The task
// tells, each tick, what the person perceives of its own aim: whether it
// wants the lead here, whether things go its way, whether it feels relieved.
// These habits then decide whether the hand steers, relaxes or pushes
// harder, and learn the trust in the partner from every relaxed approach
// (thesis L706). Plain data and pure functions; nothing allocates.
// docs/simulated-player.md ("Mode").

#include <cstdint>

namespace hb::haptics {

// what the hand does: steer along its way, relax (let the partner guide),
// or push harder to take the lead
enum class Stance : std::uint8_t { kSteer, kRelax, kTakeOver };

// one person's habits, in ticks (derived once from its parameters)
struct HabitParams {
  // a lead that is not followed for this long makes it push harder
  int reaction_ticks = 150;
  // a fight this long without the way opening makes it give way
  int fight_patience_ticks = 3000;
  // relaxed and not relieved this long, it leads again; also how long it
  // gives way after a fight
  int relax_patience_ticks = 3000;
  // how far one relaxed approach moves the trust toward what it showed
  double trust_learning = 0.2;
};

struct HabitState {
  // the belief that the partner helps when the hand relaxes
  double trust = 0.0;
  int unhappy_ticks = 0;
  int giving_way_ticks = 0;
  int relaxed_ticks = 0;
  bool relax_failed = false;
  bool relaxed_here = false;
  // the partner moved things while the person gave way
  bool partner_moved = false;
};

// a new approach (the task's zone changed): a relaxed approach that was not
// given up taught that relaxing relieves, and so did a giving way during which
// the partner moved things; but when the approach ended in a fault (`fell`),
// relying on the partner, by relaxing or giving way, taught the opposite;
// every count starts again
void begin_approach(const HabitParams& params, HabitState& state, bool fell) noexcept;

// giving way after a fight that brought nothing: true while it lasts, which
// counts down only while the partner does not move things; at its end the
// trust learns whether a partner took the lead meanwhile
bool giving_way(const HabitParams& params, HabitState& state, bool partner_moving) noexcept;

// leading: `satisfied` when things go its way; a strategic person (one that
// knows pushing harder takes the lead) pushes harder after its reaction
// time; after its fight patience a person gives way if it trusts the
// partner (trust at least 0.5), and fights on otherwise
Stance lead(const HabitParams& params, HabitState& state, bool strategic, bool satisfied) noexcept;

// relaxing: `relieved` when things go its way without it, or it is told the
// partner leads; not relieved within its patience it trusts less and leads
// again for the rest of the approach
Stance relax(const HabitParams& params, HabitState& state, bool relieved, bool strategic,
             bool satisfied) noexcept;

// the delta rule (Rescorla-Wagner style): trust moves toward 1 after a
// relaxed approach that relieved, toward 0 after one that did not
void learn_trust(const HabitParams& params, HabitState& state, bool relieved) noexcept;

}  // namespace hb::haptics
