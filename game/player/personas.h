#pragma once
// The population of simulated participants: every subject has six latent
// traits (skill, dominance, trust in the partner, attention, carefulness,
// vigour), each a standardised Student t with few degrees of freedom (unit
// variance before a hold at +-4 SD, 0.96 after it; heavier tails than a
// normal, so an occasional subject is far out), and every parameter of its
// player is a function of one or two traits plus its own small spread, held
// within bounds. A persona is a named region of the trait space (the expert:
// skill above +1 SD), drawn by conditioning; `population` is the whole. The
// distributions and why: docs/simulated-player.md.

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>

#include "haptics/hand_model.h"
#include "haptics/splitmix64.h"

namespace hb::game::player {

// the shared parts the player is made of (haptics/)
using haptics::HandParams;
using haptics::SplitMix64;

enum class Persona : std::uint8_t {
  kNovice,
  kExpert,
  kDominant,
  kSubmissive,
  kUnaware,
  kPopulation
};

inline constexpr std::array<Persona, 6> kAllPersonas{Persona::kNovice,   Persona::kExpert,
                                                     Persona::kDominant, Persona::kSubmissive,
                                                     Persona::kUnaware,  Persona::kPopulation};

const char* to_string(Persona persona) noexcept;
std::optional<Persona> parse_persona(std::string_view name) noexcept;

// the player's draws: SplitMix64 plus normal pairs for the motor noise
class PlayerRandom : public SplitMix64 {
 public:
  using SplitMix64::SplitMix64;

  // two independent standard normal draws (Box-Muller)
  std::array<double, 2> gaussian_pair() noexcept;
};

enum class Trait : std::uint8_t {
  kSkill,        // practice and motor skill: timing, precision, prediction
  kDominance,    // wanting the lead: hand-over, take-over, push, fight
  kTrust,        // trust in the partner: the prior of handing over
  kAttention,    // how quickly the eyes come back and see what is next
  kCarefulness,  // margins round pits, shortcuts, corners
  kVigour        // preferred speed: stiffness of intent, cruise force
};

inline constexpr int kTraitCount = 6;

const char* to_string(Trait trait) noexcept;

// one subject's traits, in SDs of the population (mean 0, variance 1 before
// the hold at +-4 SD, 0.96 after it)
struct SubjectTraits {
  std::array<double, kTraitCount> sd{};

  double at(Trait t) const noexcept { return sd[static_cast<std::size_t>(t)]; }
  double& at(Trait t) noexcept { return sd[static_cast<std::size_t>(t)]; }
};

// a persona: at most two traits held within [lo, hi] SD; the others free
struct TraitBound {
  Trait trait = Trait::kSkill;
  double lo_sd = -HUGE_VAL;
  double hi_sd = HUGE_VAL;
};

struct PersonaRegion {
  std::array<TraitBound, 2> bounds{};
  int count = 0;
};

const PersonaRegion& persona_region(Persona persona) noexcept;
bool in_region(const PersonaRegion& region, const SubjectTraits& traits) noexcept;

// below this trust (in SD) a subject does not use the mechanism: it never
// hands over on purpose, always takes control and does not discover the
// mechanism unexplained (the unaware region)
inline constexpr double kUnawareTrust_sd = -1.5;

// one subject: plain parameters, const while it plays
struct PlayerParams {
  Persona persona = Persona::kNovice;
  // the latent traits this subject's parameters were drawn from
  SubjectTraits traits;
  double visual_delay_s = 0.15;
  // the delay of what the hand feels (the roles changing under it)
  double haptic_delay_s = 0.06;
  // share of the visual delay the player makes up by extrapolating the ball
  double prediction = 0.5;
  // intent: F = kp e - kd v on the perceived ball error e and velocity v
  double kp_N_per_u = 0.4;
  double kd_Ns_per_u = 0.3;
  // the voluntary bandwidth: sets the minimum-jerk times of the arm (the
  // half-way time of a first-order low-pass of this corner frequency) and the
  // band of the motor noise
  double bandwidth_Hz = 3.0;
  // signal-dependent noise: SD = coefficient |command| (Harris and Wolpert 1998)
  double noise_coefficient = 0.1;
  double max_force_N = 3.0;
  // share of max_force_N used for steering; the rest is kept for taking control
  double cruise_fraction = 0.6;
  // mass and damping of this subject's hand and forearm (the arm's
  // arm_mass_kg and arm_damping_Ns_per_m; its stiffness is not used); the
  // caller sets m_per_u
  HandParams hand;
  // the ball centre kept this far from a pit, looking this far ahead
  double pit_margin_u = 1.5;
  double lookahead_s = 0.4;
  double avoid_gain_N_per_u = 1.0;
  // probability of handing over at the first corridor or target approach
  // (the prior trust in the partner; learnt from then on)
  double handover_probability = 0.8;
  // probability of taking control at each return to the open board
  double takeover_probability = 0.8;
  // drawn once: uses the mechanism even when it was not explained
  bool aware_unexplained = false;
  double handover_radius_u = 8.0;
  // a relaxed player that is not relieved within this time steers again
  double relax_patience_s = 3.0;
  // probability of heading straight for a target instead of its corridor
  double shortcut_probability = 0.0;
  // how far before a corner of its route the player turns toward the next leg
  double corner_cut_u = 4.0;
  // how long a cue (an icon that changes, a vibration that starts) keeps
  // the eyes off the board
  double glance_s = 0.3;
  // how much one relaxed approach moves the trust in the partner
  double trust_learning = 0.2;
  // how long the player fights a ball that does not go its way before it
  // gives way to the partner for relax_patience_s
  double fight_patience_s = 3.0;
  // probability, at each new target, of misreading which cylinder is next
  // and heading for another (thesis L610: "hit the cylinders in the wrong
  // order"), and how long before the player looks again and sees its error
  double wrong_target_probability = 0.0;
  double recheck_s = 2.0;
  // lapses of attention (haptics/attention_lapses.h): the rate once the time
  // on task has built up, per hour; 0: never
  double lapse_rate_per_h = 0.0;
  // the room its route keeps from the cylinders in the original game (its
  // own safety margin round an obstacle; the game's controller keeps
  // haptics::PlanInput's 1.5 u)
  double route_clearance_u = 1.5;
  // the seed of the motor noise and of the per-approach decisions
  std::uint64_t play_seed = 1;
};

// the traits of one subject of the persona's region, drawn from the seed
SubjectTraits draw_traits(Persona persona, std::uint64_t seed) noexcept;

// the parameters of a subject with these traits, each parameter's own spread
// drawn from the seed (game/player/population.cpp); persona kPopulation and
// play_seed 1 until the caller sets them
PlayerParams params_from_traits(const SubjectTraits& traits, std::uint64_t spread_seed) noexcept;

// one subject of the persona, drawn from the seed (no allocation)
PlayerParams draw_subject(Persona persona, std::uint64_t seed) noexcept;

}  // namespace hb::game::player
