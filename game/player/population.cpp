// The population's mapping from a subject's traits to its player's
// parameters: each parameter is centre + sd (w1 t1 + w2 t2 + w0 e), with the
// traits t1, t2 in SD, e the parameter's own standard normal spread,
// w0 = sqrt(1 - w1^2 - w2^2) (so the parameter's SD is about `sd`), held
// within [lo, hi]. Every number here is a choice, argued in
// docs/simulated-player.md; none was fitted to a finding of the thesis.

#include <algorithm>
#include <cmath>

#include "game/player/normals.h"
#include "game/player/personas.h"

namespace hb::game::player {
namespace {

struct Loading {
  Trait trait = Trait::kSkill;
  double weight = 0.0;
};

// the traits a parameter's latent follows, and how much
struct Loadings {
  Loading first;
  Loading second;
};

struct Mapping {
  double centre = 0.0;
  double sd = 0.0;
  Loading first;
  Loading second;
  double lo = 0.0;
  double hi = 0.0;
};

using T = Trait;

// visual feedback 150-250 ms before a correction, quicker with practice
constexpr Mapping kVisualDelay{0.165, 0.025, {T::kSkill, -0.8}, {T::kAttention, -0.3}, 0.10, 0.25};
// long-latency responses to a force, 50-100 ms
constexpr Mapping kHapticDelay{0.068, 0.010, {T::kSkill, -0.6}, {}, 0.04, 0.10};
// a practised player extrapolates the ball over more of its delay
constexpr Mapping kPrediction{0.45, 0.22, {T::kSkill, 0.8}, {}, 0.0, 0.95};
// a vigorous or dominant player's intent is stiffer
constexpr Mapping kKp{0.50, 0.12, {T::kVigour, 0.6}, {T::kDominance, 0.5}, 0.2, 1.0};
// a practised player damps its intent (less overshoot)
constexpr Mapping kKd{0.26, 0.09, {T::kSkill, 0.8}, {}, 0.02, 0.6};
// a voluntary bandwidth of a few Hz, higher with practice and vigour
constexpr Mapping kBandwidth{3.0, 0.8, {T::kSkill, 0.6}, {T::kVigour, 0.4}, 1.0, 6.0};
// motor noise CV 5-25% (Harris & Wolpert 1998; Jones, Hamilton & Wolpert 2002)
constexpr Mapping kNoise{0.14, 0.045, {T::kSkill, -0.8}, {}, 0.04, 0.30};
// inside the device's 0-4 N (thesis L222), with headroom for transients
constexpr Mapping kMaxForce{3.1, 0.25, {T::kDominance, 0.6}, {T::kVigour, 0.4}, 2.2, 3.7};
// the preferred speed: the share of the maximum used to steer
constexpr Mapping kCruise{0.63, 0.06, {T::kVigour, 0.7}, {T::kCarefulness, -0.4}, 0.4, 0.85};
// the hand's and forearm's mass is anatomy, not behaviour: no trait
constexpr Mapping kHandMass{0.34, 0.04, {}, {}, 0.22, 0.5};
// co-contraction raises the arm's impedance in a careful player (Burdet et al. 2001)
constexpr Mapping kHandDamping{4.3, 0.6, {T::kCarefulness, 0.5}, {}, 2.5, 6.5};
constexpr Mapping kPitMargin{1.2, 0.5, {T::kCarefulness, 0.6}, {T::kSkill, 0.5}, 0.0, 2.5};
constexpr Mapping kLookahead{0.33, 0.12, {T::kSkill, 0.6}, {T::kCarefulness, 0.4}, 0.0, 0.7};
constexpr Mapping kAvoidGain{1.0, 0.2, {T::kCarefulness, 0.6}, {T::kSkill, 0.3}, 0.4, 1.8};
// the prior trust: low in a dominant player, high in a trusting one
constexpr Mapping kHandover{0.62, 0.3, {T::kDominance, -0.8}, {T::kTrust, 0.4}, 0.0, 1.0};
constexpr Mapping kTakeover{0.78, 0.2, {T::kDominance, 0.8}, {}, 0.0, 1.0};
// the latent of discovering the mechanism unexplained (a latent only: no
// centre, spread or bounds); aware above kAwareAbove
constexpr Loadings kAware{{T::kSkill, 0.6}, {T::kTrust, 0.4}};
// about a third of the population discovers the mechanism unexplained
constexpr double kAwareAbove = 0.4;
constexpr Mapping kHandoverRadius{7.8, 1.6, {T::kDominance, -0.6}, {T::kSkill, 0.4}, 4.0, 12.0};
constexpr Mapping kRelaxPatience{2.3, 0.7, {T::kDominance, -0.5}, {T::kVigour, -0.4}, 0.8, 5.0};
// the mistake that makes the pits matter
constexpr Mapping kShortcut{0.10, 0.12, {T::kCarefulness, -0.6}, {T::kSkill, -0.5}, 0.0, 0.6};
// one to two ball diameters (3 u)
constexpr Mapping kCornerCut{4.0, 1.0, {T::kSkill, -0.5}, {T::kCarefulness, -0.5}, 1.0, 8.0};
// a saccade's latency (about 200 ms, Carpenter 1988) plus a short fixation
constexpr Mapping kGlance{0.35, 0.06, {T::kAttention, -0.6}, {T::kSkill, -0.4}, 0.15, 0.7};
// most of the way in 5-10 approaches; a novice changes more (power law of practice)
constexpr Mapping kTrustLearning{0.2, 0.06, {T::kSkill, -0.6}, {T::kDominance, -0.4}, 0.05, 0.45};
// of the order of the relax patience, longer for the dominant
constexpr Mapping kFightPatience{3.0, 1.3, {T::kDominance, 0.8}, {}, 0.8, 9.0};
// thesis L610: "hit the cylinders in the wrong order"
constexpr Mapping kWrongTarget{0.06, 0.035, {T::kAttention, -0.6}, {T::kSkill, -0.4}, 0.0, 0.25};
constexpr Mapping kRecheck{1.8, 0.4, {T::kAttention, -0.6}, {T::kSkill, -0.4}, 0.6, 4.0};
// lapses of attention in continuous tracking by people not sleep deprived,
// 39.3 an hour on average with an SD of about 50 between subjects (Peiris et
// al. 2006: 39.3 +- 12.9 SE, 15 subjects): a log-normal of median 24.3 and
// log-SD 0.98 has that mean and SD. Mapped on the log of the rate, within
// 1-400 an hour; an attentive subject lapses less
constexpr Mapping kLogLapseRate{3.19, 0.98, {T::kAttention, -0.7}, {}, 0.0, 6.0};
// the room a route keeps from an obstacle: a margin against colliding that
// people set by their own uncertainty (Sabes and Jordan 1997; margins scale
// with one's own motor variance, Trommershauser, Maloney and Landy 2003), so
// wider for the careful and narrower for the precise; centred on the room
// the controller keeps (1.5 u), down to where a noisy ball grazes (0.5 u)
constexpr Mapping kRouteClearance{1.5, 0.5, {T::kCarefulness, 0.6}, {T::kSkill, -0.3}, 0.5, 3.0};

// w1 t1 + w2 t2 + w0 e: about unit variance
double latent(const Loadings& l, const SubjectTraits& traits, Normals& spread) noexcept {
  const double w1 = l.first.weight;
  const double w2 = l.second.weight;
  const double w0 = std::sqrt(std::max(0.0, 1.0 - w1 * w1 - w2 * w2));
  return w1 * traits.at(l.first.trait) + w2 * traits.at(l.second.trait) + w0 * spread.next();
}

double mapped(const Mapping& m, const SubjectTraits& traits, Normals& spread) noexcept {
  return std::clamp(m.centre + m.sd * latent({m.first, m.second}, traits, spread), m.lo, m.hi);
}

void map_timing(PlayerParams& p, const SubjectTraits& t, Normals& n) noexcept {
  p.visual_delay_s = mapped(kVisualDelay, t, n);
  p.haptic_delay_s = mapped(kHapticDelay, t, n);
  p.prediction = mapped(kPrediction, t, n);
  p.bandwidth_Hz = mapped(kBandwidth, t, n);
  p.glance_s = mapped(kGlance, t, n);
  p.recheck_s = mapped(kRecheck, t, n);
}

void map_arm(PlayerParams& p, const SubjectTraits& t, Normals& n) noexcept {
  p.kp_N_per_u = mapped(kKp, t, n);
  p.kd_Ns_per_u = mapped(kKd, t, n);
  p.noise_coefficient = mapped(kNoise, t, n);
  p.max_force_N = mapped(kMaxForce, t, n);
  p.cruise_fraction = mapped(kCruise, t, n);
  p.hand.mass_kg = mapped(kHandMass, t, n);
  p.hand.damping_Ns_per_m = mapped(kHandDamping, t, n);
}

void map_care(PlayerParams& p, const SubjectTraits& t, Normals& n) noexcept {
  p.pit_margin_u = mapped(kPitMargin, t, n);
  p.lookahead_s = mapped(kLookahead, t, n);
  p.avoid_gain_N_per_u = mapped(kAvoidGain, t, n);
  p.shortcut_probability = mapped(kShortcut, t, n);
  p.corner_cut_u = mapped(kCornerCut, t, n);
  p.wrong_target_probability = mapped(kWrongTarget, t, n);
}

void map_partner(PlayerParams& p, const SubjectTraits& t, Normals& n) noexcept {
  p.handover_probability = mapped(kHandover, t, n);
  p.takeover_probability = mapped(kTakeover, t, n);
  p.aware_unexplained = latent(kAware, t, n) > kAwareAbove;
  p.handover_radius_u = mapped(kHandoverRadius, t, n);
  p.relax_patience_s = mapped(kRelaxPatience, t, n);
  p.trust_learning = mapped(kTrustLearning, t, n);
  p.fight_patience_s = mapped(kFightPatience, t, n);
  // the unaware region: no use of the mechanism at all
  if (t.at(Trait::kTrust) <= kUnawareTrust_sd) {
    p.handover_probability = 0.0;
    p.takeover_probability = 1.0;
    p.aware_unexplained = false;
  }
}

// drawn after every other parameter, so that adding them left the earlier
// draws as they were: first the lapse rate, then the route's room
void map_late_additions(PlayerParams& p, const SubjectTraits& t, Normals& n) noexcept {
  p.lapse_rate_per_h = std::exp(mapped(kLogLapseRate, t, n));
  p.route_clearance_u = mapped(kRouteClearance, t, n);
}

}  // namespace

PlayerParams params_from_traits(const SubjectTraits& traits, std::uint64_t spread_seed) noexcept {
  Normals n(spread_seed);
  PlayerParams p;
  p.persona = Persona::kPopulation;
  p.traits = traits;
  map_timing(p, traits, n);
  map_arm(p, traits, n);
  map_care(p, traits, n);
  map_partner(p, traits, n);
  map_late_additions(p, traits, n);
  return p;
}

}  // namespace hb::game::player
