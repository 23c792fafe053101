#include "game/player/personas.h"

#include <numbers>

namespace hb::game::player {
namespace {

// The ranges are choices, argued in docs/simulated-player.md. Shared
// reasoning: visual-motor delays of 100-250 ms, a voluntary bandwidth of a
// few Hz, a motor-noise coefficient of 5-25% of the command, forces inside
// the device's 0-4 N (thesis L222) with headroom for transients, and a grip
// of a few hundred grams around the hand model's default of 0.3 kg, 4 N s/m.

// careless and impatient: late, little prediction, stiff, noisy, small margins
constexpr PersonaDistribution kNovice{
    .visual_delay_s = {0.17, 0.22},
    .haptic_delay_s = {0.07, 0.09},
    .prediction = {0.0, 0.3},
    .kp_N_per_u = {0.5, 0.8},
    .kd_Ns_per_u = {0.05, 0.2},
    .bandwidth_Hz = {1.5, 3.0},
    .noise_coefficient = {0.15, 0.25},
    .max_force_N = {2.6, 3.4},
    .cruise_fraction = {0.65, 0.8},
    .hand_mass_kg = {0.3, 0.45},
    .hand_damping_Ns_per_m = {3.0, 5.0},
    .pit_margin_u = {0.0, 0.6},
    .lookahead_s = {0.0, 0.2},
    .avoid_gain_N_per_u = {0.5, 1.0},
    .handover_probability = {0.4, 0.7},
    .takeover_probability = {0.6, 0.9},
    .aware_unexplained_probability = {0.1, 0.3},
    .handover_radius_u = {5.0, 8.0},
    .relax_patience_s = {2.0, 4.0},
    .shortcut_probability = {0.2, 0.4},
    .corner_cut_u = {4.0, 7.0},
    .glance_s = {0.35, 0.5},
    .trust_learning = {0.2, 0.35},
    .fight_patience_s = {2.0, 4.0},
};

// quick, predictive, well damped, quiet, careful near pits, uses the mechanism
constexpr PersonaDistribution kExpert{
    .visual_delay_s = {0.12, 0.15},
    .haptic_delay_s = {0.05, 0.07},
    .prediction = {0.6, 0.9},
    .kp_N_per_u = {0.35, 0.5},
    .kd_Ns_per_u = {0.3, 0.45},
    .bandwidth_Hz = {3.0, 5.0},
    .noise_coefficient = {0.05, 0.1},
    .max_force_N = {2.8, 3.6},
    .cruise_fraction = {0.5, 0.65},
    .hand_mass_kg = {0.25, 0.35},
    .hand_damping_Ns_per_m = {3.5, 5.0},
    .pit_margin_u = {1.5, 2.2},
    .lookahead_s = {0.4, 0.6},
    .avoid_gain_N_per_u = {1.0, 1.5},
    .handover_probability = {0.8, 0.95},
    .takeover_probability = {0.8, 0.95},
    .aware_unexplained_probability = {0.4, 0.7},
    .handover_radius_u = {7.0, 10.0},
    .relax_patience_s = {2.0, 3.0},
    .shortcut_probability = {0.0, 0.0},
    .corner_cut_u = {2.0, 4.0},
    .glance_s = {0.2, 0.3},
    .trust_learning = {0.1, 0.2},
    .fight_patience_s = {1.5, 3.0},
};

// wants the lead: rarely hands over, always takes control, pushes hard
constexpr PersonaDistribution kDominant{
    .visual_delay_s = {0.13, 0.17},
    .haptic_delay_s = {0.05, 0.07},
    .prediction = {0.4, 0.7},
    .kp_N_per_u = {0.45, 0.65},
    .kd_Ns_per_u = {0.2, 0.35},
    .bandwidth_Hz = {2.5, 4.0},
    .noise_coefficient = {0.08, 0.14},
    .max_force_N = {3.0, 3.6},
    .cruise_fraction = {0.6, 0.75},
    .hand_mass_kg = {0.3, 0.4},
    .hand_damping_Ns_per_m = {3.5, 5.0},
    .pit_margin_u = {1.0, 1.8},
    .lookahead_s = {0.3, 0.5},
    .avoid_gain_N_per_u = {1.0, 1.5},
    .handover_probability = {0.05, 0.2},
    .takeover_probability = {0.95, 1.0},
    .aware_unexplained_probability = {0.3, 0.5},
    .handover_radius_u = {5.0, 7.0},
    .relax_patience_s = {1.0, 2.0},
    .shortcut_probability = {0.0, 0.1},
    .corner_cut_u = {3.0, 6.0},
    .glance_s = {0.25, 0.4},
    .trust_learning = {0.1, 0.2},
    .fight_patience_s = {4.0, 8.0},
};

// lets the robot lead: hands over nearly always, takes control now and then
constexpr PersonaDistribution kSubmissive{
    .visual_delay_s = {0.14, 0.18},
    .haptic_delay_s = {0.06, 0.08},
    .prediction = {0.3, 0.6},
    .kp_N_per_u = {0.3, 0.45},
    .kd_Ns_per_u = {0.3, 0.45},
    .bandwidth_Hz = {2.0, 3.5},
    .noise_coefficient = {0.08, 0.14},
    .max_force_N = {2.6, 3.2},
    .cruise_fraction = {0.5, 0.65},
    .hand_mass_kg = {0.3, 0.4},
    .hand_damping_Ns_per_m = {4.0, 6.0},
    .pit_margin_u = {1.2, 2.0},
    .lookahead_s = {0.3, 0.5},
    .avoid_gain_N_per_u = {0.8, 1.2},
    .handover_probability = {0.9, 1.0},
    .takeover_probability = {0.3, 0.6},
    .aware_unexplained_probability = {0.3, 0.6},
    .handover_radius_u = {8.0, 12.0},
    .relax_patience_s = {1.0, 2.0},
    .shortcut_probability = {0.0, 0.05},
    .corner_cut_u = {2.0, 4.0},
    .glance_s = {0.3, 0.45},
    .trust_learning = {0.2, 0.3},
    .fight_patience_s = {1.0, 2.0},
};

// an average player who never uses the mechanism on purpose (plays as under EC)
constexpr PersonaDistribution kUnaware{
    .visual_delay_s = {0.14, 0.19},
    .haptic_delay_s = {0.06, 0.08},
    .prediction = {0.2, 0.6},
    .kp_N_per_u = {0.4, 0.6},
    .kd_Ns_per_u = {0.2, 0.4},
    .bandwidth_Hz = {2.0, 4.0},
    .noise_coefficient = {0.08, 0.18},
    .max_force_N = {2.6, 3.4},
    .cruise_fraction = {0.55, 0.7},
    .hand_mass_kg = {0.28, 0.4},
    .hand_damping_Ns_per_m = {3.5, 5.0},
    .pit_margin_u = {0.8, 1.6},
    .lookahead_s = {0.2, 0.5},
    .avoid_gain_N_per_u = {0.8, 1.2},
    .handover_probability = {0.0, 0.0},
    .takeover_probability = {1.0, 1.0},
    .aware_unexplained_probability = {0.0, 0.0},
    .handover_radius_u = {6.0, 8.0},
    .relax_patience_s = {2.0, 3.0},
    .shortcut_probability = {0.0, 0.1},
    .corner_cut_u = {3.0, 6.0},
    .glance_s = {0.3, 0.45},
    .trust_learning = {0.1, 0.2},
    .fight_patience_s = {2.0, 4.0},
};

double draw(PlayerRandom& rng, const Range& r) noexcept {
  return rng.uniform(r.lo, r.hi);
}

// a persona's seeds live in separate streams, so subject 3 of the novices is
// not subject 3 of the experts with other ranges
constexpr std::uint64_t kPersonaSalt = 0x51ed27e5a1c0ffeeULL;

}  // namespace

std::array<double, 2> PlayerRandom::gaussian_pair() noexcept {
  // 1 - u keeps the logarithm's argument in (0, 1]
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(a), r * std::sin(a)};
}

const char* to_string(Persona persona) noexcept {
  switch (persona) {
    case Persona::kNovice:
      return "novice";
    case Persona::kExpert:
      return "expert";
    case Persona::kDominant:
      return "dominant";
    case Persona::kSubmissive:
      return "submissive";
    case Persona::kUnaware:
      return "unaware";
  }
  return "novice";
}

std::optional<Persona> parse_persona(std::string_view name) noexcept {
  for (const Persona p : kAllPersonas) {
    if (name == to_string(p)) return p;
  }
  return std::nullopt;
}

const PersonaDistribution& persona_distribution(Persona persona) noexcept {
  switch (persona) {
    case Persona::kNovice:
      return kNovice;
    case Persona::kExpert:
      return kExpert;
    case Persona::kDominant:
      return kDominant;
    case Persona::kSubmissive:
      return kSubmissive;
    case Persona::kUnaware:
      return kUnaware;
  }
  return kNovice;
}

PlayerParams draw_subject(Persona persona, std::uint64_t seed) noexcept {
  const PersonaDistribution& d = persona_distribution(persona);
  PlayerRandom rng(seed ^ (kPersonaSalt * (static_cast<std::uint64_t>(persona) + 1)));
  PlayerParams p;
  p.persona = persona;
  p.visual_delay_s = draw(rng, d.visual_delay_s);
  p.haptic_delay_s = draw(rng, d.haptic_delay_s);
  p.prediction = draw(rng, d.prediction);
  p.kp_N_per_u = draw(rng, d.kp_N_per_u);
  p.kd_Ns_per_u = draw(rng, d.kd_Ns_per_u);
  p.bandwidth_Hz = draw(rng, d.bandwidth_Hz);
  p.noise_coefficient = draw(rng, d.noise_coefficient);
  p.max_force_N = draw(rng, d.max_force_N);
  p.cruise_fraction = draw(rng, d.cruise_fraction);
  p.hand.mass_kg = draw(rng, d.hand_mass_kg);
  p.hand.damping_Ns_per_m = draw(rng, d.hand_damping_Ns_per_m);
  p.pit_margin_u = draw(rng, d.pit_margin_u);
  p.lookahead_s = draw(rng, d.lookahead_s);
  p.avoid_gain_N_per_u = draw(rng, d.avoid_gain_N_per_u);
  p.handover_probability = draw(rng, d.handover_probability);
  p.takeover_probability = draw(rng, d.takeover_probability);
  p.aware_unexplained = rng.uniform() < draw(rng, d.aware_unexplained_probability);
  p.handover_radius_u = draw(rng, d.handover_radius_u);
  p.relax_patience_s = draw(rng, d.relax_patience_s);
  p.shortcut_probability = draw(rng, d.shortcut_probability);
  p.corner_cut_u = draw(rng, d.corner_cut_u);
  p.glance_s = draw(rng, d.glance_s);
  p.trust_learning = draw(rng, d.trust_learning);
  p.fight_patience_s = draw(rng, d.fight_patience_s);
  p.play_seed = rng.next();
  return p;
}

}  // namespace hb::game::player
