#pragma once
// Personas of the simulated player: each a set of parameter distributions
// (uniform ranges) from which one subject is drawn per seed, so that a
// virtual experiment has differences between subjects. The ranges and why
// they are what they are: docs/simulated-player.md.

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

enum class Persona : std::uint8_t { kNovice, kExpert, kDominant, kSubmissive, kUnaware };

inline constexpr std::array<Persona, 5> kAllPersonas{Persona::kNovice, Persona::kExpert,
                                                     Persona::kDominant, Persona::kSubmissive,
                                                     Persona::kUnaware};

const char* to_string(Persona persona) noexcept;
std::optional<Persona> parse_persona(std::string_view name) noexcept;

// the player's draws: SplitMix64 plus normal pairs for the motor noise
class PlayerRandom : public SplitMix64 {
 public:
  using SplitMix64::SplitMix64;

  // two independent standard normal draws (Box-Muller)
  std::array<double, 2> gaussian_pair() noexcept;
};

// a uniform range; lo == hi is a fixed value
struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

// the distributions of one persona (uniform in each range)
struct PersonaDistribution {
  Range visual_delay_s;
  // the delay of what the hand feels (the roles changing under it)
  Range haptic_delay_s;
  // share of the visual delay the player makes up by extrapolating the ball
  Range prediction;
  Range kp_N_per_u;
  Range kd_Ns_per_u;
  Range bandwidth_Hz;
  Range noise_coefficient;
  Range max_force_N;
  // share of max_force_N used for steering; the rest is kept for taking control
  Range cruise_fraction;
  Range hand_mass_kg;
  Range hand_damping_Ns_per_m;
  Range pit_margin_u;
  Range lookahead_s;
  Range avoid_gain_N_per_u;
  // probability of handing over at the first corridor or target approach
  // (the prior trust in the partner; learnt from then on)
  Range handover_probability;
  // probability of taking control at each return to the open board
  Range takeover_probability;
  // probability that a subject who was not told of the mechanism uses it anyway
  Range aware_unexplained_probability;
  Range handover_radius_u;
  Range relax_patience_s;
  // probability of heading straight for a target instead of its corridor
  Range shortcut_probability;
  // how far before a corner of its route the player turns toward the next leg
  Range corner_cut_u;
  // how long a cue (an icon that changes, a vibration that starts) keeps
  // the eyes off the board
  Range glance_s;
  // how much one relaxed approach moves the trust in the partner
  Range trust_learning;
  // how long the player fights a ball that does not go its way before it
  // gives way to the partner for relax_patience_s
  Range fight_patience_s;
};

// one subject: plain parameters, const while it plays
struct PlayerParams {
  Persona persona = Persona::kNovice;
  double visual_delay_s = 0.15;
  double haptic_delay_s = 0.06;
  double prediction = 0.5;
  // intent: F = kp e - kd v on the perceived ball error e and velocity v
  double kp_N_per_u = 0.4;
  double kd_Ns_per_u = 0.3;
  // the corner frequency of the first-order low-pass on the intent
  double bandwidth_Hz = 3.0;
  // signal-dependent noise: SD = coefficient |command| (Harris and Wolpert 1998)
  double noise_coefficient = 0.1;
  double max_force_N = 3.0;
  double cruise_fraction = 0.6;
  // mass and damping of this subject's grip; the caller sets m_per_u
  HandParams hand;
  // the ball centre kept this far from a pit, looking this far ahead
  double pit_margin_u = 1.5;
  double lookahead_s = 0.4;
  double avoid_gain_N_per_u = 1.0;
  double handover_probability = 0.8;
  double takeover_probability = 0.8;
  // drawn once: uses the mechanism even when it was not explained
  bool aware_unexplained = false;
  double handover_radius_u = 8.0;
  // a relaxed player that is not relieved within this time steers again
  double relax_patience_s = 3.0;
  double shortcut_probability = 0.0;
  double corner_cut_u = 4.0;
  double glance_s = 0.3;
  double trust_learning = 0.2;
  double fight_patience_s = 3.0;
  // the seed of the motor noise and of the per-approach decisions
  std::uint64_t play_seed = 1;
};

const PersonaDistribution& persona_distribution(Persona persona) noexcept;

// one subject of the persona, drawn from the seed (no allocation)
PlayerParams draw_subject(Persona persona, std::uint64_t seed) noexcept;

}  // namespace hb::game::player
