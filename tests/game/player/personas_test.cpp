// The population of simulated participants and its persona regions
// (game/player/personas.h, docs/simulated-player.md).
#include "game/player/personas.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "game/player/simulated_player.h"

namespace hb::game::player {
namespace {

// a parameter, read from a subject, and the bounds docs/simulated-player.md gives it
struct Field {
  const char* name;
  std::function<double(const PlayerParams&)> get;
  double lo;
  double hi;
};

// the ring of percepts holds kPerceptRing - 1 ticks of delay (255 ms at 1 kHz)
constexpr double kRingDelay_s = (kPerceptRing - 1) * 0.001;

std::vector<Field> fields() {
  return {
      {"visual_delay_s", [](const PlayerParams& p) { return p.visual_delay_s; }, 0.10, 0.25},
      {"haptic_delay_s", [](const PlayerParams& p) { return p.haptic_delay_s; }, 0.04, 0.10},
      {"prediction", [](const PlayerParams& p) { return p.prediction; }, 0.0, 0.95},
      {"kp_N_per_u", [](const PlayerParams& p) { return p.kp_N_per_u; }, 0.2, 1.0},
      {"kd_Ns_per_u", [](const PlayerParams& p) { return p.kd_Ns_per_u; }, 0.02, 0.6},
      {"bandwidth_Hz", [](const PlayerParams& p) { return p.bandwidth_Hz; }, 1.0, 6.0},
      {"noise_coefficient", [](const PlayerParams& p) { return p.noise_coefficient; }, 0.04, 0.30},
      {"max_force_N", [](const PlayerParams& p) { return p.max_force_N; }, 2.2, 3.7},
      {"cruise_fraction", [](const PlayerParams& p) { return p.cruise_fraction; }, 0.4, 0.85},
      {"hand_mass_kg", [](const PlayerParams& p) { return p.hand.mass_kg; }, 0.22, 0.5},
      {"hand_damping", [](const PlayerParams& p) { return p.hand.damping_Ns_per_m; }, 2.5, 6.5},
      {"pit_margin_u", [](const PlayerParams& p) { return p.pit_margin_u; }, 0.0, 2.5},
      {"lookahead_s", [](const PlayerParams& p) { return p.lookahead_s; }, 0.0, 0.7},
      {"avoid_gain", [](const PlayerParams& p) { return p.avoid_gain_N_per_u; }, 0.4, 1.8},
      {"handover_probability", [](const PlayerParams& p) { return p.handover_probability; }, 0.0,
       1.0},
      {"takeover_probability", [](const PlayerParams& p) { return p.takeover_probability; }, 0.0,
       1.0},
      {"handover_radius_u", [](const PlayerParams& p) { return p.handover_radius_u; }, 4.0, 12.0},
      {"relax_patience_s", [](const PlayerParams& p) { return p.relax_patience_s; }, 0.8, 5.0},
      {"shortcut_probability", [](const PlayerParams& p) { return p.shortcut_probability; }, 0.0,
       0.6},
      {"corner_cut_u", [](const PlayerParams& p) { return p.corner_cut_u; }, 1.0, 8.0},
      {"glance_s", [](const PlayerParams& p) { return p.glance_s; }, 0.15, 0.7},
      {"trust_learning", [](const PlayerParams& p) { return p.trust_learning; }, 0.05, 0.45},
      {"fight_patience_s", [](const PlayerParams& p) { return p.fight_patience_s; }, 0.8, 9.0},
      {"wrong_target_probability", [](const PlayerParams& p) { return p.wrong_target_probability; },
       0.0, 0.25},
      {"recheck_s", [](const PlayerParams& p) { return p.recheck_s; }, 0.6, 4.0},
      {"lapse_rate_per_h", [](const PlayerParams& p) { return p.lapse_rate_per_h; }, 1.0,
       std::exp(6.0)},
      {"route_clearance_u", [](const PlayerParams& p) { return p.route_clearance_u; }, 0.5, 3.0},
  };
}

std::vector<PlayerParams> draws(Persona persona, int n) {
  std::vector<PlayerParams> out;
  for (int seed = 1; seed <= n; ++seed)
    out.push_back(draw_subject(persona, static_cast<std::uint64_t>(seed)));
  return out;
}

double median(const std::vector<PlayerParams>& subjects,
              const std::function<double(const PlayerParams&)>& get) {
  std::vector<double> v;
  for (const PlayerParams& p : subjects) v.push_back(get(p));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

TEST(Personas, TheSameSeedGivesTheSameSubjectAndNamesRoundTrip) {
  for (const Persona persona : kAllPersonas) {
    const PlayerParams a = draw_subject(persona, 7);
    const PlayerParams b = draw_subject(persona, 7);
    const PlayerParams c = draw_subject(persona, 8);
    EXPECT_EQ(std::memcmp(a.traits.sd.data(), b.traits.sd.data(), sizeof a.traits.sd), 0);
    for (const Field& f : fields()) EXPECT_EQ(f.get(a), f.get(b)) << f.name;
    EXPECT_EQ(a.aware_unexplained, b.aware_unexplained);
    EXPECT_EQ(a.play_seed, b.play_seed);
    EXPECT_EQ(a.persona, persona);
    EXPECT_NE(a.play_seed, c.play_seed);
    EXPECT_NE(a.kp_N_per_u, c.kp_N_per_u) << to_string(persona);
    EXPECT_NE(a.traits.at(Trait::kTrust), c.traits.at(Trait::kTrust)) << to_string(persona);
    const SubjectTraits t = draw_traits(persona, 7);
    EXPECT_EQ(std::memcmp(t.sd.data(), a.traits.sd.data(), sizeof t.sd), 0);
    EXPECT_EQ(parse_persona(to_string(persona)), persona);
  }
  EXPECT_EQ(parse_persona("population"), Persona::kPopulation);
  EXPECT_FALSE(parse_persona("genius").has_value());
  // a persona's subject is not the population's subject of the same seed
  EXPECT_NE(draw_subject(Persona::kExpert, 3).play_seed,
            draw_subject(Persona::kPopulation, 3).play_seed);
}

TEST(Personas, EveryDrawnFieldStaysWithinItsBounds) {
  for (const Persona persona : kAllPersonas) {
    for (const PlayerParams& p : draws(persona, 2000)) {
      for (const Field& f : fields()) {
        ASSERT_GE(f.get(p), f.lo) << to_string(persona) << " " << f.name;
        ASSERT_LE(f.get(p), f.hi) << to_string(persona) << " " << f.name;
        ASSERT_TRUE(std::isfinite(f.get(p))) << f.name;
      }
      ASSERT_LT(p.max_force_N, 4.0);  // thesis L222: the 0-4 N range
      ASSERT_LE(p.visual_delay_s, kRingDelay_s);
      ASSERT_LE(p.haptic_delay_s, kRingDelay_s);
    }
  }
}

TEST(Personas, EachPersonasSubjectsLieInItsRegion) {
  for (const Persona persona : kAllPersonas) {
    for (const PlayerParams& p : draws(persona, 500)) {
      ASSERT_TRUE(in_region(persona_region(persona), p.traits)) << to_string(persona);
    }
  }
  for (const PlayerParams& p : draws(Persona::kExpert, 200))
    EXPECT_GT(p.traits.at(Trait::kSkill), 1.0);
  for (const PlayerParams& p : draws(Persona::kNovice, 200)) {
    EXPECT_LT(p.traits.at(Trait::kSkill), 0.0);
    EXPECT_LT(p.traits.at(Trait::kCarefulness), 0.0);
  }
  for (const PlayerParams& p : draws(Persona::kDominant, 200))
    EXPECT_GT(p.traits.at(Trait::kDominance), 1.0);
  for (const PlayerParams& p : draws(Persona::kSubmissive, 200))
    EXPECT_LT(p.traits.at(Trait::kDominance), -1.0);
  // the whole population has subjects outside every region
  int outside = 0;
  for (const PlayerParams& p : draws(Persona::kPopulation, 200))
    outside += in_region(persona_region(Persona::kExpert), p.traits) ? 0 : 1;
  EXPECT_GT(outside, 150);
}

TEST(Personas, TheUnawareNeverUsesTheMechanismNorDoesAnyoneInItsRegion) {
  for (const PlayerParams& p : draws(Persona::kUnaware, 200)) {
    EXPECT_LE(p.traits.at(Trait::kTrust), kUnawareTrust_sd);
    EXPECT_FALSE(p.aware_unexplained);
    EXPECT_EQ(p.handover_probability, 0.0);
    EXPECT_EQ(p.takeover_probability, 1.0);
  }
  // in the population the unaware are those of low trust, a few percent
  int unaware = 0;
  for (const PlayerParams& p : draws(Persona::kPopulation, 1000)) {
    const bool low = p.traits.at(Trait::kTrust) <= kUnawareTrust_sd;
    unaware += low ? 1 : 0;
    if (low) {
      EXPECT_EQ(p.handover_probability, 0.0);
    } else if (p.traits.at(Trait::kDominance) < 0.0) {
      EXPECT_GT(p.handover_probability, 0.0);
    }
  }
  EXPECT_GT(unaware, 20);
  EXPECT_LT(unaware, 100);
}

TEST(Personas, DifferFromThePopulationInTheDocumentedDirection) {
  const auto all = draws(Persona::kPopulation, 801);
  const auto expert = draws(Persona::kExpert, 801);
  const auto novice = draws(Persona::kNovice, 801);
  const auto dominant = draws(Persona::kDominant, 801);
  const auto submissive = draws(Persona::kSubmissive, 801);
  auto delay = [](const PlayerParams& p) { return p.visual_delay_s; };
  auto noise = [](const PlayerParams& p) { return p.noise_coefficient; };
  auto margin = [](const PlayerParams& p) { return p.pit_margin_u; };
  auto shortcut = [](const PlayerParams& p) { return p.shortcut_probability; };
  auto handover = [](const PlayerParams& p) { return p.handover_probability; };
  auto takeover = [](const PlayerParams& p) { return p.takeover_probability; };
  auto fight = [](const PlayerParams& p) { return p.fight_patience_s; };
  EXPECT_LT(median(expert, delay), median(all, delay) - 0.015);
  EXPECT_LT(median(expert, noise), median(all, noise) - 0.03);
  EXPECT_GT(median(novice, delay), median(all, delay) + 0.01);
  EXPECT_LT(median(novice, margin), median(all, margin) - 0.3);
  EXPECT_GT(median(novice, shortcut), median(all, shortcut) + 0.05);
  EXPECT_LT(median(dominant, handover), median(all, handover) - 0.2);
  EXPECT_GT(median(dominant, fight), median(all, fight) + 1.0);
  EXPECT_GT(median(submissive, handover), median(all, handover) + 0.2);
  EXPECT_LT(median(submissive, takeover), median(all, takeover) - 0.15);
  // subject by subject the dominant hands over less than the submissive of
  // the same seed, but for the submissive who lie in the unaware region too
  // (trust below -1.5 SD, about 5%) and never hand over
  int fewer = 0;
  for (std::size_t i = 0; i < 801; ++i)
    fewer += dominant[i].handover_probability < submissive[i].handover_probability ? 1 : 0;
  EXPECT_GT(fewer, 720);
}

// the lapses of attention (docs/simulated-player.md, "Lapses of attention"):
// the population's rate has the source's mean (39.3 an hour) about a median
// of 24.3, and an attentive subject lapses less
TEST(Personas, TheLapseRateHasItsSourcesMeanAndFallsWithAttention) {
  const std::vector<PlayerParams> all = draws(Persona::kPopulation, 4000);
  const auto rate = [](const PlayerParams& p) { return p.lapse_rate_per_h; };
  double sum = 0.0;
  for (const PlayerParams& p : all) sum += rate(p);
  EXPECT_NEAR(median(all, rate), 24.3, 2.0);
  EXPECT_NEAR(sum / static_cast<double>(all.size()), 39.3, 5.0);
  std::vector<PlayerParams> attentive, inattentive;
  for (const PlayerParams& p : all) {
    const double a = p.traits.at(Trait::kAttention);
    if (a > 0.67) attentive.push_back(p);
    if (a < -0.67) inattentive.push_back(p);
  }
  EXPECT_GT(median(inattentive, rate), 2.0 * median(attentive, rate));
}

// the room a route keeps round the original game's cylinders: centred on
// the controller's 1.5 u, wider for the careful
TEST(Personas, TheRoutesRoomIsCentredOnTheControllersAndWiderForTheCareful) {
  const std::vector<PlayerParams> all = draws(Persona::kPopulation, 4000);
  const auto room = [](const PlayerParams& p) { return p.route_clearance_u; };
  EXPECT_NEAR(median(all, room), 1.5, 0.05);
  std::vector<PlayerParams> careful, careless;
  for (const PlayerParams& p : all) {
    const double c = p.traits.at(Trait::kCarefulness);
    if (c > 0.67) careful.push_back(p);
    if (c < -0.67) careless.push_back(p);
  }
  EXPECT_GT(median(careful, room), median(careless, room) + 0.4);
}

TEST(Personas, ThePopulationSpreadsAndHasAFewFarOutSubjects) {
  const auto all = draws(Persona::kPopulation, 1000);
  int far_values = 0;
  int far_subjects = 0;
  for (int i = 0; i < kTraitCount; ++i) {
    double sum = 0.0;
    double sum2 = 0.0;
    int far = 0;
    for (const PlayerParams& p : all) {
      const double t = p.traits.sd[static_cast<std::size_t>(i)];
      sum += t;
      sum2 += t * t;
      far += std::abs(t) > 2.5 ? 1 : 0;
    }
    const double mean = sum / 1000.0;
    const double sd = std::sqrt(sum2 / 1000.0 - mean * mean);
    SCOPED_TRACE(to_string(static_cast<Trait>(i)));
    EXPECT_LT(std::abs(mean), 0.1);
    EXPECT_GT(sd, 0.85);
    EXPECT_LT(sd, 1.15);
    EXPECT_GE(far, 8);  // 23 expected of 1000; a normal gives 12, a uniform 0
    EXPECT_LE(far, 45);
    far_values += far;
  }
  for (const PlayerParams& p : all) {
    const bool far = std::any_of(p.traits.sd.begin(), p.traits.sd.end(),
                                 [](double t) { return std::abs(t) > 2.5; });
    far_subjects += far ? 1 : 0;
  }
  // heavier tails than a normal's: 1.24% of values beyond 2.5 SD (74 of 6000)
  EXPECT_GT(far_values, 100);
  // about one subject in eight is far out on some trait: a few in a study of 30
  EXPECT_GT(far_subjects, 70);
  EXPECT_LT(far_subjects, 200);
  // the parameters spread too: the range of visual delays spans 80 ms
  double lo = 1.0;
  double hi = 0.0;
  for (const PlayerParams& p : all) {
    lo = std::min(lo, p.visual_delay_s);
    hi = std::max(hi, p.visual_delay_s);
  }
  EXPECT_GT(hi - lo, 0.08);
}

}  // namespace
}  // namespace hb::game::player
