#include "haptics/path_planner.h"

#include <algorithm>
#include <cmath>

#include "haptics/segment.h"

namespace hb::haptics {
namespace {

// a straight line between route points keeps this share of the clearance
constexpr double kLineShare = 2.0 / 3.0;
// how far round a blocked cell the nearest routed one is looked for (cells)
constexpr int kSearchRings = 8;
constexpr std::int16_t kBlocked = -2;
constexpr std::int16_t kUnreached = -1;

constexpr std::array<std::array<int, 2>, 8> kNeighbours{
    {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};

}  // namespace

int PathPlanner::cell_of(const Eigen::Vector2d& p) const noexcept {
  const auto index = [](double v, double half, double cell) {
    const double i = std::floor((v + half) / cell);
    return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(kPlanCells - 1)));
  };
  return index(p.y(), half_u_.y(), cell_u_.y()) * kPlanCells +
         index(p.x(), half_u_.x(), cell_u_.x());
}

Eigen::Vector2d PathPlanner::centre_of(int cell) const noexcept {
  const int i = cell % kPlanCells, j = cell / kPlanCells;
  return {-half_u_.x() + (i + 0.5) * cell_u_.x(), -half_u_.y() + (j + 0.5) * cell_u_.y()};
}

// whether a ball centred at p overlaps a cylinder (others with extra_u room)
bool PathPlanner::blocked_at(const Eigen::Vector2d& p, double extra_u) const noexcept {
  for (int i = 0; i < obstacle_count_; ++i) {
    const Obstacle& o = obstacles_[static_cast<std::size_t>(i)];
    const double room = o.radius_u + ball_radius_u_ + (i == goal_ ? 0.0 : extra_u);
    if ((p - o.centre_u).squaredNorm() < room * room) return true;
  }
  return false;
}

// a ball rolled straight from a to b passes every cylinder but the target
// (one it already leans on it may roll away from, never closer to)
bool PathPlanner::clear_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const noexcept {
  for (int i = 0; i < obstacle_count_; ++i) {
    if (i == goal_) continue;
    const Obstacle& o = obstacles_[static_cast<std::size_t>(i)];
    const double room = std::min(o.radius_u + ball_radius_u_ + kLineShare * clearance_u_,
                                 (a - o.centre_u).norm() - 1e-9);
    if (segment_distance(a, b, o.centre_u) < room) return false;
  }
  return true;
}

void PathPlanner::plan(const PlanInput& in) noexcept {
  obstacle_count_ = static_cast<int>(std::min<std::size_t>(in.obstacles.size(), kPlanMaxObstacles));
  std::copy_n(in.obstacles.begin(), obstacle_count_, obstacles_.begin());
  goal_ = in.goal >= 0 && in.goal < obstacle_count_ ? in.goal : -1;
  aimed_cell_ = -1;
  ball_radius_u_ = in.ball_radius_u;
  clearance_u_ = std::max(0.0, in.clearance_u);
  half_u_ = (in.board_half_u.array() - in.ball_radius_u).max(1e-3).matrix();
  cell_u_ = half_u_ * (2.0 / kPlanCells);
  if (goal_ < 0) return;
  const Obstacle& g = obstacles_[static_cast<std::size_t>(goal_)];
  // a cell touches the target when the ball there is within a cell of it
  const double touch = g.radius_u + ball_radius_u_ + std::max(cell_u_.norm(), 0.75);
  int tail = 0;
  for (int c = 0; c < kCount; ++c) {
    const Eigen::Vector2d p = centre_of(c);
    distance_[static_cast<std::size_t>(c)] = blocked_at(p, clearance_u_) ? kBlocked : kUnreached;
    if (distance_[static_cast<std::size_t>(c)] == kUnreached && (p - g.centre_u).norm() < touch) {
      distance_[static_cast<std::size_t>(c)] = 0;
      queue_[static_cast<std::size_t>(tail++)] = static_cast<std::int16_t>(c);
    }
  }
  spread_from(tail);
}

// breadth first from the queued target cells; a diagonal step only where
// both cells beside it are free, so a route never cuts a blocked corner
void PathPlanner::spread_from(int tail) noexcept {
  const auto free_at = [this](int i, int j) {
    return i >= 0 && j >= 0 && i < kPlanCells && j < kPlanCells &&
           distance_[static_cast<std::size_t>(j * kPlanCells + i)] != kBlocked;
  };
  for (int head = 0; head < tail; ++head) {
    const int c = queue_[static_cast<std::size_t>(head)];
    const int i = c % kPlanCells, j = c / kPlanCells;
    for (const auto& [di, dj] : kNeighbours) {
      if (!free_at(i + di, j + dj) || !free_at(i + di, j) || !free_at(i, j + dj)) continue;
      const auto n = static_cast<std::size_t>((j + dj) * kPlanCells + i + di);
      if (distance_[n] != kUnreached) continue;
      distance_[n] = static_cast<std::int16_t>(distance_[static_cast<std::size_t>(c)] + 1);
      queue_[static_cast<std::size_t>(tail++)] = static_cast<std::int16_t>(n);
    }
  }
}

// the cell itself when it has a route, else the nearest one that has (and,
// given seen_from, that a ball there can roll to in a straight line)
int PathPlanner::nearest_routed(int cell, const Eigen::Vector2d* seen_from) const noexcept {
  if (distance_[static_cast<std::size_t>(cell)] >= 0) return cell;
  const int i0 = cell % kPlanCells, j0 = cell / kPlanCells;
  int best = -1, best_d2 = 0;
  for (int r = 1; r <= kSearchRings && best < 0; ++r) {
    for (int j = std::max(0, j0 - r); j <= std::min(kPlanCells - 1, j0 + r); ++j) {
      for (int i = std::max(0, i0 - r); i <= std::min(kPlanCells - 1, i0 + r); ++i) {
        const int c = j * kPlanCells + i;
        const int d2 = (i - i0) * (i - i0) + (j - j0) * (j - j0);
        if (distance_[static_cast<std::size_t>(c)] < 0 || (best >= 0 && d2 >= best_d2)) continue;
        if (seen_from != nullptr && !clear_line(*seen_from, centre_of(c))) continue;
        best = c;
        best_d2 = d2;
      }
    }
  }
  return best;
}

// the neighbour one step nearer the target (-1 at the target)
int PathPlanner::downhill(int cell) const noexcept {
  const int i = cell % kPlanCells, j = cell / kPlanCells;
  int best = -1;
  std::int16_t best_d = distance_[static_cast<std::size_t>(cell)];
  for (const auto& [di, dj] : kNeighbours) {
    if (i + di < 0 || j + dj < 0 || i + di >= kPlanCells || j + dj >= kPlanCells) continue;
    const int n = (j + dj) * kPlanCells + i + di;
    const std::int16_t d = distance_[static_cast<std::size_t>(n)];
    if (d >= 0 && d < best_d) {
      best = n;
      best_d = d;
    }
  }
  return best;
}

void PathPlanner::plan_from(PlanInput input, const Eigen::Vector2d& from) noexcept {
  plan(input);
  if (reachable(from) || input.clearance_u <= kSqueezeClearance_u) return;
  input.clearance_u = kSqueezeClearance_u;
  plan(input);
}

// a ball leaning on a cylinder counts as where the nearest free cell is
bool PathPlanner::reachable(const Eigen::Vector2d& p) const noexcept {
  return planned() && nearest_routed(cell_of(p), nullptr) >= 0;
}

Eigen::Vector2d PathPlanner::aim(const Eigen::Vector2d& p, double lookahead_u) noexcept {
  if (!planned()) return p;
  const int cell = cell_of(p);
  // again in a new cell, or where a push within the cell has put a cylinder
  // between the ball and an aim it saw (it would press into the cylinder and
  // stay in this cell for good)
  if (cell != aimed_cell_ || (aimed_seen_ && !clear_line(p, aimed_u_))) {
    aimed_u_ = aim_from(p, lookahead_u);
    aimed_cell_ = cell;
    aimed_seen_ = clear_line(p, aimed_u_);
  }
  return aimed_u_;
}

// the cell the route is taken up from: a ball off the route (leaning on a
// cylinder, or wedged between two) goes to the nearest routed cell it can
// roll to straight, back out of the gap rather than through it; only when it
// sees none, to the nearest routed cell at all
int PathPlanner::entry_cell(const Eigen::Vector2d& p) const noexcept {
  const int under = cell_of(p);
  const int seen = nearest_routed(under, &p);
  return seen >= 0 ? seen : nearest_routed(under, nullptr);
}

Eigen::Vector2d PathPlanner::aim_from(const Eigen::Vector2d& p, double lookahead_u) const noexcept {
  const Eigen::Vector2d target = obstacles_[static_cast<std::size_t>(goal_)].centre_u;
  if (clear_line(p, target)) return target;
  int c = entry_cell(p);
  if (c < 0) return target;  // walled in: push for it all the same
  // never the cell under the ball: the aim leads on, at least to the next
  // cell down the route when no farther one is in sight
  int best = c != cell_of(p) ? c : downhill(c);
  if (best < 0) return target;  // on the target's rim
  double along_u = 0.0;
  for (int n = downhill(c); n >= 0 && along_u < lookahead_u; c = n, n = downhill(c)) {
    along_u += (centre_of(n) - centre_of(c)).norm();
    if (clear_line(p, centre_of(n))) best = n;
  }
  return centre_of(best);
}

}  // namespace hb::haptics
