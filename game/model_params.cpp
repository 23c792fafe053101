#include "game/model_params.h"

#include <cmath>
#include <sstream>

namespace hb::game {
namespace {

// Appendix A prints some gains per servo tick (docs/model.md); these convert.
constexpr double kTick_s = haptics::kServoPeriod_s;
constexpr double per_tick2_to_per_s2(double g) {
  return g / (kTick_s * kTick_s);
}
constexpr double per_tick_to_per_s(double g) {
  return g / kTick_s;
}

// thesis Table A.1: both versions use a 0.4 kg ball (SPEC 9 for the modified)
constexpr double kBallMass_kg = 0.4;

void set_original(ModelParams& p) {
  // Table A.1, original version
  p.board.width_u = 40.0;
  p.board.depth_u = 40.0;
  p.board.ball_radius_u = 4.0;
  // Table A.2, all per tick: K_p,ON and K_d,ON are mass-normalised
  p.negotiation.k_on_N_per_u = kBallMass_kg * per_tick2_to_per_s2(9.0e-7);
  p.negotiation.d_on_Ns_per_u = kBallMass_kg * per_tick_to_per_s(0.00155);
  p.negotiation.kp_ct_per_s2 = per_tick2_to_per_s2(9.0e-7);
  p.negotiation.kd_ct_per_s = per_tick_to_per_s(9.0e-4);
}

void set_modified(ModelParams& p) {
  // Table A.1, modified version
  p.board.width_u = 80.0;
  p.board.depth_u = 80.0;
  p.board.ball_radius_u = 1.5;
  // Table A.3: K_p,ON printed in N/u, K_d,ON per tick (mass-normalised)
  p.negotiation.k_on_N_per_u = 0.5;
  p.negotiation.d_on_Ns_per_u = kBallMass_kg * per_tick_to_per_s(0.0015);
  p.negotiation.kp_ct_per_s2 = per_tick2_to_per_s2(5.0e-6);
  p.negotiation.kd_ct_per_s = per_tick_to_per_s(3.5e-3);
}

}  // namespace

std::string_view to_string(GameVersion v) noexcept {
  return v == GameVersion::kOriginal ? "original" : "modified";
}

bool within(double v, const Range& r) noexcept {
  if (!std::isfinite(v)) return false;
  return (r.lo_open ? v > r.lo : v >= r.lo) && v <= r.hi;
}

std::string range_text(const Range& r) {
  std::ostringstream s;
  s << "in " << (r.lo_open ? "(" : "[") << r.lo << ", " << r.hi << "]";
  return s.str();
}

ModelParams default_params(GameVersion version) {
  ModelParams p;
  p.version = version;
  p.board.ball_mass_kg = kBallMass_kg;
  if (version == GameVersion::kOriginal) {
    set_original(p);
  } else {
    set_modified(p);
  }
  finish_params(p);
  return p;
}

void finish_params(ModelParams& p) {
  p.path.reach_radius_u = p.reach_radius_u.value_or(2.0 * p.board.ball_radius_u);
}

}  // namespace hb::game
