#include "game/measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "haptics/role_exchange.h"
#include "haptics/segment.h"

namespace hb::game {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) noexcept {
  return a.x() * b.y() - a.y() * b.x();
}

// a convex polygon holds the point when it is on one side of every edge
bool inside_convex(const std::array<Eigen::Vector2d, kMaxPitCorners>& corners, int n,
                   const Eigen::Vector2d& q) noexcept {
  bool any_left = false;
  bool any_right = false;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = corners[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = corners[static_cast<std::size_t>((i + 1) % n)];
    const double c = cross(b - a, q - a);
    any_left = any_left || c > 0.0;
    any_right = any_right || c < 0.0;
  }
  return !(any_left && any_right);
}

// the nearest-rank percentile of the histogram, as the upper edge of its
// bin, never above the largest force seen
double histogram_percentile(const std::array<std::uint32_t, kFeltForceBins>& bins,
                            std::int64_t count, double max_N) noexcept {
  if (count == 0) return 0.0;
  const auto rank =
      static_cast<std::int64_t>(std::ceil(kFeltForcePercentile * static_cast<double>(count)));
  std::int64_t seen = 0;
  for (std::size_t i = 0; i < kFeltForceBins; ++i) {
    seen += bins[i];
    if (seen >= rank) return std::min(static_cast<double>(i + 1) * kFeltForceBin_N, max_N);
  }
  return max_N;
}

// the squared distance from q to the nearest edge of the polygon
double edge_distance_u2(const std::array<Eigen::Vector2d, kMaxPitCorners>& corners, int n,
                        const Eigen::Vector2d& q) noexcept {
  double d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = corners[static_cast<std::size_t>(i)];
    const Eigen::Vector2d& b = corners[static_cast<std::size_t>((i + 1) % n)];
    d2 = std::min(d2, (q - haptics::nearest_on_segment(a, b, q)).squaredNorm());
  }
  return d2;
}

double ratio(double num, double den) noexcept {
  return den > 0.0 ? num / den : 0.0;
}

}  // namespace

const char* to_string(Place place) noexcept {
  switch (place) {
    case Place::kOutside:
      return "outside";
    case Place::kInPit:
      return "in_pit";
    case Place::kAtEntrance:
      return "at_entrance";
    case Place::kAtExit:
      return "at_exit";
  }
  return "";
}

MeasuresParams make_measures_params(const RulesParams& rules, double dt_s) {
  MeasuresParams p;
  p.dt_s = dt_s;
  p.targets = static_cast<int>(std::min(rules.targets.size(), std::size_t{kMaxTargets}));
  for (std::size_t i = 0; i < static_cast<std::size_t>(p.targets); ++i) {
    p.target_centre_u[i] = rules.targets[i].centre_u;
  }
  p.pits = static_cast<int>(std::min(rules.pits.size(), std::size_t{kMaxPits}));
  for (std::size_t i = 0; i < static_cast<std::size_t>(p.pits); ++i) {
    const auto& poly = rules.pits[i].polygon_u;
    const std::size_t n = std::min(poly.size(), std::size_t{kMaxPitCorners});
    p.pit_corner_count[i] = static_cast<int>(n);
    for (std::size_t c = 0; c < n; ++c) p.pit_corners_u[i][c] = poly[c];
  }
  p.via_points = static_cast<int>(std::min(rules.via_points.size(), std::size_t{kMaxTargets}));
  for (std::size_t i = 0; i < static_cast<std::size_t>(p.via_points); ++i) {
    p.via_entrance_u[i] = rules.via_points[i].entrance_u;
  }
  p.region_reach_u = kPitRegion_ball_diameters * 2.0 * rules.ball_radius_u;
  return p;
}

PlaceOf place_of(const MeasuresParams& p, const Eigen::Vector2d& ball_u,
                 const std::array<TargetState, kMaxTargets>& targets) noexcept {
  for (int i = 0; i < p.pits; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (inside_convex(p.pit_corners_u[k], p.pit_corner_count[k], ball_u)) {
      return {Place::kInPit, i};
    }
  }
  const int regions = std::min(p.via_points, p.targets);
  for (int i = 0; i < regions; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double d = haptics::segment_distance(p.via_entrance_u[k], p.target_centre_u[k], ball_u);
    if (d > p.region_reach_u) continue;
    return {targets[k] == TargetState::kDone ? Place::kAtExit : Place::kAtEntrance, i};
  }
  return {};
}

double strip_area_u2(double s0_u, double e0_u, double s1_u, double e1_u) noexcept {
  const double ds = std::abs(s1_u - s0_u);
  const double a0 = std::abs(e0_u);
  const double a1 = std::abs(e1_u);
  if (e0_u * e1_u >= 0.0) return 0.5 * ds * (a0 + a1);
  // the ball crosses the ideal path at a fraction a0 / (a0 + a1) of the step
  return 0.5 * ds * (a0 * a0 + a1 * a1) / (a0 + a1);
}

// a new segment starts when a target is done and the next becomes current
// (the ball reached target i at T_i, L350); a fault that undoes the targets,
// or the last target done, leaves no segment until the next target is done
void TrialMeasurer::track_segment(const Sample& s) noexcept {
  if (!has_previous_) return;
  const GameSample& g = s.game;
  const GameSample& was = previous_.game;
  if (g.target == was.target && g.collected == was.collected) return;
  segment_ = Segment{};
  const bool next = g.collected == was.collected + 1 && g.collected >= 1 && g.target >= 0 &&
                    was.target >= 0 && g.target < p_.targets && was.target < p_.targets;
  if (!next) return;
  const Eigen::Vector2d a = p_.target_centre_u[static_cast<std::size_t>(was.target)];
  const Eigen::Vector2d b = p_.target_centre_u[static_cast<std::size_t>(g.target)];
  segment_.length_u = (b - a).norm();
  if (!(segment_.length_u > 0.0)) return;
  segment_.active = true;
  segment_.a_u = a;
  segment_.dir = (b - a) / segment_.length_u;
  segment_.start_s = s.t_s;
  ++open_.segments;
}

// e(t): the shortest distance from the ball to the ideal segment (L350)
void TrialMeasurer::add_segment_tick(const Sample& s) noexcept {
  if (!segment_.active) return;
  const Eigen::Vector2d r = s.ball_u - segment_.a_u;
  const double raw_along = r.dot(segment_.dir);
  const double along = std::clamp(raw_along, 0.0, segment_.length_u);
  const double offset = cross(segment_.dir, r);
  const double e = (r - along * segment_.dir).norm();
  if (!segment_.fresh) {
    open_.path_deviation_u2 += strip_area_u2(segment_.along_u, segment_.offset_u, along, offset);
  }
  segment_.fresh = false;
  segment_.along_u = along;
  segment_.offset_u = offset;
  open_.itae_u_s2 += (s.t_s - segment_.start_s) * e * p_.dt_s;
  open_.itae_trial_time_u_s2 += (s.t_s - trial_start_s_) * e * p_.dt_s;
}

// the tick before moved the points under its forces (forward differences:
// the force of tick k times the displacement from tick k to k + 1)
void TrialMeasurer::add_interval(const Sample& s) noexcept {
  if (!has_previous_) return;
  const Sample& q = previous_;
  const Eigen::Vector2d d_hip = s.hip_u - q.hip_u;
  const Eigen::Vector2d d_cip = s.cip_u - q.cip_u;
  const Eigen::Vector2d d_ball = s.ball_u - q.ball_u;
  open_.path_length_u += d_ball.norm();
  open_.e_h_N_u += std::abs(q.f_hip_N.dot(d_hip));
  open_.e_c_N_u += std::abs(q.f_cip_N.dot(d_cip));
  open_.w_h_N_u += std::abs(q.f_hip_N.dot(d_ball));
  open_.w_c_N_u += std::abs(q.f_cip_N.dot(d_ball));
  open_.w_total_N_u += std::abs((q.f_hip_N + q.f_cip_N).dot(d_ball));
}

// what a tick adds for its own 1 ms: the spring's energy, the felt force,
// the disagreement, the roles
void TrialMeasurer::add_rectangle(const Sample& s) noexcept {
  const double dt = p_.dt_s;
  for (Eigen::Index a = 0; a < 2; ++a) {
    const double k = s.stiffness.k_hn_N_per_u(a);
    // 1/2 K x^2 with x = F_HIP / K_HN: the extension that gave the tick's force
    if (k > 0.0) open_.spring_energy_N_u_s += 0.5 * s.f_hip_N(a) * s.f_hip_N(a) / k * dt;
  }
  open_.route_deviation_u_s += (s.ball_u - s.path_point_u).norm() * dt;
  const double felt = s.f_hip_N.norm();
  felt_force_sum_N_ += felt;
  open_.felt_force_max_N = std::max(open_.felt_force_max_N, felt);
  const auto bin = static_cast<std::size_t>(
      std::min(std::floor(felt / kFeltForceBin_N), static_cast<double>(kFeltForceBins - 1)));
  ++felt_force_bins_[bin];
  const double opposing = s.f_hip_N.dot(s.f_cip_N);
  if (opposing < 0.0) {
    ++disagreement_ticks_;
    open_.disagreement_impulse_N_s += -opposing / std::max(felt, s.f_cip_N.norm()) * dt;
  }
  for (std::size_t axis = 0; axis < 2; ++axis) {
    const int st = s.roles.state[axis];
    if (st >= 1 && st <= 4) ++state_ticks_[axis][static_cast<std::size_t>(st - 1)];
  }
  if (s.roles.icon_human > s.roles.icon_robot) ++human_leads_ticks_;
  ++ticks_;
}

TrialMeasurer::TrialMeasurer(const MeasuresParams& params) : p_(params) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(p_.pits); ++i) {
    const int n = p_.pit_corner_count[i];
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (int c = 0; c < n; ++c) centre += p_.pit_corners_u[i][static_cast<std::size_t>(c)];
    if (n > 0) centre /= n;
    double radius = 0.0;
    for (int c = 0; c < n; ++c) {
      radius = std::max(radius, (p_.pit_corners_u[i][static_cast<std::size_t>(c)] - centre).norm());
    }
    pit_centre_u_[i] = centre;
    pit_radius_u_[i] = radius;
  }
}

// the ticks with the ball in a pit (the game's fall, and the way out of it)
// do not count: the ticks before the fall have brought the clearance to
// about 0. Squared distances; the root is taken when the trial closes
void TrialMeasurer::add_pit_clearance(const Sample& s) noexcept {
  if (s.game.in_pit >= 0) return;
  const double least = std::sqrt(std::min(pit_clearance_min_u2_, 1e150));
  for (std::size_t i = 0; i < static_cast<std::size_t>(p_.pits); ++i) {
    const double reach = least + pit_radius_u_[i];
    if ((s.ball_u - pit_centre_u_[i]).squaredNorm() >= reach * reach) continue;
    pit_clearance_min_u2_ =
        std::min(pit_clearance_min_u2_,
                 edge_distance_u2(p_.pit_corners_u[i], p_.pit_corner_count[i], s.ball_u));
  }
}

void TrialMeasurer::add_sample(const Sample& s) noexcept {
  if (!trial_started_) {
    trial_start_s_ = s.t_s;
    trial_started_ = true;
  }
  track_segment(s);
  add_segment_tick(s);
  add_interval(s);
  add_rectangle(s);
  add_pit_clearance(s);
  previous_ = s;
  has_previous_ = true;
}

void TrialMeasurer::add_exchange(const Event& e, const Sample& s) noexcept {
  ++open_.role_exchanges;
  const auto who = static_cast<haptics::RoleInitiator>(e.initiator);
  const bool took = who == haptics::RoleInitiator::kHumanTakeover;
  const bool handed = who == haptics::RoleInitiator::kHumanHandover;
  if (took) ++open_.exchanges_human_takeover;
  if (handed) ++open_.exchanges_human_handover;
  if (!took && !handed) return;
  const PlaceOf at = place_of(p_, s.ball_u, s.game.targets);
  ++open_.control_points_by_place[took ? 0 : 1][static_cast<std::size_t>(at.place)];
  if (open_.control_point_count >= kMaxControlPoints) {
    ++open_.control_points_dropped;
    return;
  }
  open_.control_points[static_cast<std::size_t>(open_.control_point_count++)] = {
      s.t_s, took, s.ball_u, at.place, at.index};
}

void TrialMeasurer::close(const Event& e) noexcept {
  TrialMeasures& m = open_;
  const double dt = p_.dt_s;
  const double t = e.completion_time_s;
  m.completion_time_s = t;
  m.faults = e.count;
  m.faults_per_s = ratio(m.faults, t);
  m.e_h_per_s_N_u_per_s = ratio(m.e_h_N_u, t);
  m.e_c_per_s_N_u_per_s = ratio(m.e_c_N_u, t);
  m.w_h_per_s_N_u_per_s = ratio(m.w_h_N_u, t);
  m.w_c_per_s_N_u_per_s = ratio(m.w_c_N_u, t);
  m.w_total_per_s_N_u_per_s = ratio(m.w_total_N_u, t);
  m.eta_h = ratio(m.w_h_N_u, m.e_h_N_u);
  m.eta_c = ratio(m.w_c_N_u, m.e_c_N_u);
  m.eta_total = ratio(m.w_total_N_u, m.e_h_N_u + m.e_c_N_u);
  for (std::size_t axis = 0; axis < 2; ++axis) {
    for (std::size_t st = 0; st < 4; ++st) {
      m.time_in_state_s[axis][st] = static_cast<double>(state_ticks_[axis][st]) * dt;
    }
  }
  const auto ticks = static_cast<double>(ticks_);
  m.human_control_share = ticks_ > 0 ? static_cast<double>(human_leads_ticks_) / ticks : 0.0;
  m.felt_force_mean_N = ticks_ > 0 ? felt_force_sum_N_ / ticks : 0.0;
  m.felt_force_p95_N = histogram_percentile(felt_force_bins_, ticks_, m.felt_force_max_N);
  m.disagreement_time_s = static_cast<double>(disagreement_ticks_) * dt;
  m.pit_clearance_min_u = pit_clearance_min_u2_ < kNoClearanceYet_u2
                              ? std::sqrt(pit_clearance_min_u2_)
                              : std::numeric_limits<double>::quiet_NaN();
  last_ = m;
  open_ = TrialMeasures{};
  segment_ = Segment{};
  ticks_ = 0;
  human_leads_ticks_ = 0;
  state_ticks_ = {};
  disagreement_ticks_ = 0;
  felt_force_sum_N_ = 0.0;
  pit_clearance_min_u2_ = kNoClearanceYet_u2;
  felt_force_bins_.fill(0);
  trial_started_ = false;
}

bool TrialMeasurer::add_event(const Event& e, const Sample& s) noexcept {
  switch (e.type) {
    case EventType::kTrialStart:
      trial_start_s_ = e.t_s;
      trial_started_ = true;
      return false;
    case EventType::kRoleExchange:
      add_exchange(e, s);
      return false;
    case EventType::kTrialEnd:
      close(e);
      return true;
    default:
      return false;
  }
}

}  // namespace hb::game
