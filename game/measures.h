#pragma once
// The measures of a trial (thesis §3.3.3 L336-358, §3.4.5 L548-582, and a few
// beyond the thesis), accumulated online one tick at a time, allocation-free,
// from the tick's sample and events; the same accumulator reads a saved log
// back. Names, units, formulas and choices: docs/measures.md.

#include <array>
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "game/rules.h"
#include "game/sample.h"

namespace hb::game {

// where on the board a control exchange happened (docs/measures.md)
enum class Place : std::uint8_t { kOutside, kInPit, kAtEntrance, kAtExit };

const char* to_string(Place place) noexcept;

// risk: a target's pit region is its corridor and the corridor's mouth: the
// ball's centre within this many ball diameters of the line from the
// target's entrance via point to the target (the line the game's controller
// calls the corridor, game/rules.cpp; the corridor is 7 u wide, L472)
inline constexpr double kPitRegion_ball_diameters = 1.0;
// the most exchange points a trial keeps; later ones are counted, not kept
inline constexpr int kMaxControlPoints = 64;
// the felt-force histogram: 1 mN bins up to 16.384 N (twice the device's
// 8.5 N peak); a larger force falls in the last bin (the max stays exact)
inline constexpr double kFeltForceBin_N = 0.001;
inline constexpr std::size_t kFeltForceBins = 16384;
// the nearest-rank percentile of the felt force reported
inline constexpr double kFeltForcePercentile = 0.95;

// built once from the rules (targets, pits, via points) and the servo period
struct MeasuresParams {
  double dt_s = 0.001;
  int targets = 0;
  std::array<Eigen::Vector2d, kMaxTargets> target_centre_u{};
  int pits = 0;
  std::array<std::array<Eigen::Vector2d, kMaxPitCorners>, kMaxPits> pit_corners_u{};
  std::array<int, kMaxPits> pit_corner_count{};
  // one per target in the modified game (via points); 0 in the original
  int via_points = 0;
  std::array<Eigen::Vector2d, kMaxTargets> via_entrance_u{};
  // the pit region's half-width about the entrance-target line
  double region_reach_u = 3.0;
};

MeasuresParams make_measures_params(const RulesParams& rules, double dt_s);

// where the ball is: in a pit (index); in a target's pit region (target
// index) on its way in (the target not yet done: "entering the pits", L699)
// or on its way out (the target done: "exiting"); or outside (index -1)
struct PlaceOf {
  Place place = Place::kOutside;
  int index = -1;
};

PlaceOf place_of(const MeasuresParams& p, const Eigen::Vector2d& ball_u,
                 const std::array<TargetState, kMaxTargets>& targets) noexcept;

// a moment the human took control (a human-initiated takeover) or handed it
// over (a human-initiated handover), and where the ball was
struct ControlPoint {
  double t_s = 0.0;
  bool took = false;
  Eigen::Vector2d ball_u{0.0, 0.0};
  Place place = Place::kOutside;
  int index = -1;
};

struct TrialMeasures {
  // experiment I (L338-358)
  double completion_time_s = 0.0;
  double path_length_u = 0.0;
  double path_deviation_u2 = 0.0;
  double route_deviation_u_s = 0.0;
  double itae_u_s2 = 0.0;
  double itae_trial_time_u_s2 = 0.0;
  double spring_energy_N_u_s = 0.0;
  int segments = 0;
  // experiment II (L552-582); per_s: divided by the completion time
  int faults = 0;
  double faults_per_s = 0.0;
  double e_h_N_u = 0.0;
  double e_c_N_u = 0.0;
  double w_h_N_u = 0.0;
  double w_c_N_u = 0.0;
  double w_total_N_u = 0.0;
  double e_h_per_s_N_u_per_s = 0.0;
  double e_c_per_s_N_u_per_s = 0.0;
  double w_h_per_s_N_u_per_s = 0.0;
  double w_c_per_s_N_u_per_s = 0.0;
  double w_total_per_s_N_u_per_s = 0.0;
  double eta_h = 0.0;
  double eta_c = 0.0;
  double eta_total = 0.0;
  // role exchange patterns
  int role_exchanges = 0;
  int exchanges_human_takeover = 0;
  int exchanges_human_handover = 0;
  std::array<std::array<double, 4>, 2> time_in_state_s{};
  double human_control_share = 0.0;
  // [took, handed][place]
  std::array<std::array<int, 4>, 2> control_points_by_place{};
  int control_point_count = 0;
  int control_points_dropped = 0;
  std::array<ControlPoint, kMaxControlPoints> control_points{};
  // beyond the thesis
  double felt_force_mean_N = 0.0;
  double felt_force_p95_N = 0.0;
  double felt_force_max_N = 0.0;
  double disagreement_time_s = 0.0;
  double disagreement_impulse_N_s = 0.0;
  // the least distance from the ball's centre to a pit's edge over the ticks
  // the ball is not in a pit (a fall is the centre crossing an edge): how
  // near the trial came to a fault; NaN in a level without pits
  double pit_clearance_min_u = 0.0;
};

// the measures of the open trial, fed tick by tick: add_sample with the
// tick's sample, then add_event with each of its events; a trial_end event
// closes the trial (its measures in last()) and opens the next
class TrialMeasurer {
 public:
  explicit TrialMeasurer(const MeasuresParams& params);
  void add_sample(const Sample& s) noexcept;
  // true when the event closed a trial
  bool add_event(const Event& e, const Sample& s) noexcept;
  const TrialMeasures& last() const noexcept { return last_; }

 private:
  // the squared pit clearance before the trial's first tick outside a pit
  static constexpr double kNoClearanceYet_u2 = 1e300;
  // the straight segment from the last target's centre to the current one's
  struct Segment {
    bool active = false;
    bool fresh = true;
    Eigen::Vector2d a_u{0.0, 0.0};
    Eigen::Vector2d dir{1.0, 0.0};
    double length_u = 0.0;
    double start_s = 0.0;
    double along_u = 0.0;
    double offset_u = 0.0;
  };
  void track_segment(const Sample& s) noexcept;
  void add_segment_tick(const Sample& s) noexcept;
  void add_interval(const Sample& s) noexcept;
  void add_rectangle(const Sample& s) noexcept;
  void add_exchange(const Event& e, const Sample& s) noexcept;
  void add_pit_clearance(const Sample& s) noexcept;
  void close(const Event& e) noexcept;

  MeasuresParams p_;
  TrialMeasures open_;
  TrialMeasures last_;
  Segment segment_;
  bool has_previous_ = false;
  Sample previous_;
  double trial_start_s_ = 0.0;
  bool trial_started_ = false;
  std::int64_t ticks_ = 0;
  std::int64_t human_leads_ticks_ = 0;
  std::array<std::array<std::int64_t, 4>, 2> state_ticks_{};
  std::int64_t disagreement_ticks_ = 0;
  double felt_force_sum_N_ = 0.0;
  // a circle round each pit (centre of its corners, radius to the farthest):
  // a pit whose circle lies farther than the least clearance yet is skipped
  std::array<Eigen::Vector2d, kMaxPits> pit_centre_u_{};
  std::array<double, kMaxPits> pit_radius_u_{};
  double pit_clearance_min_u2_ = kNoClearanceYet_u2;
  std::array<std::uint32_t, kFeltForceBins> felt_force_bins_{};
};

// the area between the segment [s0, s1] of the ideal path and the ball's
// path, the ball's offset going linearly from e0 to e1 (signed): a
// trapezoid, or two triangles when the ball crosses the path
double strip_area_u2(double s0_u, double e0_u, double s1_u, double e1_u) noexcept;

}  // namespace hb::game
