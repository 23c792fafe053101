#include "game/level.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <sstream>

#include "game/assets_dir.h"
#include "game/input_error.h"
#include "game/json_input.h"
#include "game/random.h"
#include "game/text_file.h"
#include "haptics/path_planner.h"
#include "haptics/polygon.h"

namespace hb::game {
namespace {

using nlohmann::json;

// draws of one cylinder before a set counts as jammed, and sets drawn
// before the level is rejected
constexpr int kPlacementAttempts = 2000;
constexpr int kSetAttempts = 500;

// every solid cylinder of a level is one obstacle of the player's view
static_assert(kMaxTargets <= player::kViewMaxObstacles);
static_assert(kMaxTargets <= player::kViewMaxCylinders);

std::string describe(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

namespace R = ranges;

void read_board(const JsonInput& in, const json& root, Level& level) {
  if (root.contains("board")) {
    const json& b = root["board"];
    in.check_keys(b, "board", {"width_u", "depth_u"});
    if (b.contains("width_u"))
      level.width_u = in.number(b["width_u"], "board.width_u", R::kBoardSize_u);
    if (b.contains("depth_u"))
      level.depth_u = in.number(b["depth_u"], "board.depth_u", R::kBoardSize_u);
  }
  if (root.contains("ball")) {
    const json& b = root["ball"];
    in.check_keys(b, "ball", {"radius_u", "mass_kg", "start_u"});
    if (b.contains("radius_u"))
      level.ball_radius_u = in.number(b["radius_u"], "ball.radius_u", R::kBallRadius_u);
    if (b.contains("mass_kg"))
      level.ball_mass_kg = in.number(b["mass_kg"], "ball.mass_kg", R::kMass_kg);
    if (b.contains("start_u"))
      level.ball_start_u = in.vec2(b["start_u"], "ball.start_u", R::kPosition_u);
  }
  if (2.0 * level.ball_radius_u >= std::min(level.width_u, level.depth_u)) {
    in.fail_at(
        root.contains("ball") && root["ball"].contains("radius_u") ? "ball.radius_u" : "board",
        "the ball (radius " + describe(level.ball_radius_u) + ") does not fit the board");
  }
}

void read_cylinders(const JsonInput& in, const json& list, Level& level) {
  if (!list.is_array()) in.fail_at("cylinders", "expected a list");
  if (list.size() > static_cast<std::size_t>(kMaxTargets)) {
    in.fail_at("cylinders", "at most " + std::to_string(kMaxTargets) + " cylinders (got " +
                                std::to_string(list.size()) + ")");
  }
  const bool sensor = level.version == GameVersion::kModified;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string f = "cylinders[" + std::to_string(i) + "]";
    in.check_keys(list[i], f, {"centre_u", "radius_u"});
    if (!list[i].contains("centre_u")) in.fail_at(f + ".centre_u", "missing");
    physics::Cylinder c;
    c.centre_u = in.vec2(list[i]["centre_u"], f + ".centre_u", R::kPosition_u);
    if (list[i].contains("radius_u"))
      c.radius_u = in.number(list[i]["radius_u"], f + ".radius_u", R::kCylinderRadius_u);
    c.sensor = sensor;
    level.cylinders.push_back(c);
  }
}

// the index among all cylinders of the n-th solid one (solid_obstacles' order)
int nth_solid(const std::vector<physics::Cylinder>& cylinders, std::size_t n) {
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    if (!cylinders[i].sensor && n-- == 0) return static_cast<int>(i);
  }
  return -1;
}

// the first solid cylinder (its index among the level's cylinders) that the
// ball cannot roll from its start to touch, or -1. The way may pass the others
// with the room the route planner keeps when there is no roomier way
// (kSqueezeClearance_u): a layout the check let through with less (it allowed
// 0.1 u) left a target the planner had no route to, and a ball pushed
// straight at it wedged in a gap narrower than itself (docs/levels.md). A
// sensor cylinder of the modified game is no obstacle.
int first_unreachable(const Level& level) {
  std::array<player::ViewObstacle, player::kViewMaxObstacles> solid{};
  const std::size_t n = solid_obstacles(level.cylinders, solid);
  haptics::PathPlanner planner;
  for (std::size_t goal = 0; goal < n; ++goal) {
    planner.plan({Eigen::Vector2d(level.width_u / 2.0, level.depth_u / 2.0), level.ball_radius_u,
                  std::span(solid.data(), n), static_cast<int>(goal),
                  haptics::kSqueezeClearance_u});
    if (!planner.reachable(level.ball_start_u)) return nth_solid(level.cylinders, goal);
  }
  return -1;
}

// the nearest distance from p to the polygon's edges
double distance_to_edges(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

// whether a disc shares area with the polygon (touching is no overlap)
bool disc_overlaps(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& c, double r) {
  return haptics::inside_polygon(poly, c) || distance_to_edges(poly, c) < r;
}

bool disc_overlaps_any_pit(const Level& level, const Eigen::Vector2d& c, double r) {
  return std::any_of(level.pits.begin(), level.pits.end(),
                     [&](const Pit& p) { return disc_overlaps(p.polygon_u, c, r); });
}

struct Placement {
  int count = 8;
  double radius_u = 2.5, spacing_u = 10.0;
  double half_x_u = 14.0, half_z_u = 14.0;  // where centres may lie
  double clear_of_start_u = 10.0;
};

// one set drawn uniformly, each centre far enough from the others and from
// the start, and off every pit; false if it jams before the set is full
bool draw_set(const Placement& p, SplitMix64& rng, Level& level) {
  const bool sensor = level.version == GameVersion::kModified;
  for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
    const Eigen::Vector2d c(rng.uniform(-p.half_x_u, p.half_x_u),
                            rng.uniform(-p.half_z_u, p.half_z_u));
    if ((c - level.ball_start_u).norm() < p.clear_of_start_u) continue;
    if (disc_overlaps_any_pit(level, c, p.radius_u)) continue;
    const bool crowded = std::any_of(
        level.cylinders.begin(), level.cylinders.end(),
        [&](const physics::Cylinder& o) { return (o.centre_u - c).norm() < p.spacing_u; });
    if (!crowded) level.cylinders.push_back({c, p.radius_u, sensor});
    if (static_cast<int>(level.cylinders.size()) == p.count) return true;
  }
  return false;
}

// cylinders drawn uniformly inside the margin, each at least min_spacing_u
// from the others (centre to centre) and clear of the ball's start. The
// numbers are checked first so that every draw is a valid level: no
// overlap, none outside the board, none on the ball.
void draw_cylinders(const JsonInput& in, const json& spec, Level& level, std::uint64_t seed) {
  const std::string rc = "random_cylinders";
  in.check_keys(spec, rc, {"count", "radius_u", "min_spacing_u", "margin_u", "clear_of_start_u"});
  const auto num = [&](const char* key, const Range& range, double fallback) {
    return spec.contains(key) ? in.number(spec[key], rc + "." + key, range) : fallback;
  };
  const int count = spec.contains("count")
                        ? static_cast<int>(in.integer(spec["count"], rc + ".count", 1, kMaxTargets))
                        : 8;
  const double radius = num("radius_u", R::kCylinderRadius_u, 2.5);
  const double spacing = num("min_spacing_u", R::kDistance_u, 10.0);
  const double margin = num("margin_u", R::kDistance_u, 6.0);
  const double clear = num("clear_of_start_u", R::kDistance_u, 10.0);
  const auto field = [&](const char* key) { return spec.contains(key) ? rc + "." + key : rc; };
  if (spacing < 2.0 * radius) {
    in.fail_at(field("min_spacing_u"), "must be at least the cylinders' diameter (" +
                                           describe(2.0 * radius) + "), or they overlap");
  }
  if (margin < radius) {
    in.fail_at(field("margin_u"), "must be at least the cylinders' radius (" + describe(radius) +
                                      "), or they stick out of the board");
  }
  if (2.0 * margin >= std::min(level.width_u, level.depth_u)) {
    in.fail_at(field("margin_u"), "leaves no room on the board");
  }
  if (clear < radius + level.ball_radius_u) {
    in.fail_at(field("clear_of_start_u"),
               "must be at least the ball's radius plus the cylinders' (" +
                   describe(radius + level.ball_radius_u) + "), or the ball starts inside one");
  }
  SplitMix64 rng(seed ^ 0x6c6576656cull);  // "level": placement has its own stream
  const Placement place{
      count, radius, spacing, level.width_u / 2.0 - margin, level.depth_u / 2.0 - margin, clear};
  // a set that jams, or has a cylinder walled in by the others and the
  // walls, is drawn again: every target of a game must be reachable
  for (int set = 0; set < kSetAttempts; ++set) {
    if (draw_set(place, rng, level) && first_unreachable(level) < 0) return;
    level.cylinders.clear();
  }
  in.fail_at(rc, "cannot place " + std::to_string(count) +
                     " cylinders with this spacing, each reachable by the ball");
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// whether segments ab and cd meet (touching counts)
bool segments_meet(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  const auto on = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                     double side) {
    return side == 0.0 && r.x() >= std::min(p.x(), q.x()) && r.x() <= std::max(p.x(), q.x()) &&
           r.y() >= std::min(p.y(), q.y()) && r.y() <= std::max(p.y(), q.y());
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

// why a pit's polygon is no convex polygon, or empty: a bow-tie crosses
// itself, a repeated corner or three corners in a line has no real corner
std::string polygon_problem(const std::vector<Eigen::Vector2d>& poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (poly[i] == poly[j])
        return "corners " + std::to_string(j) + " and " + std::to_string(i) + " are the same point";
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_meet(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) {
        return "crosses itself (edges " + std::to_string(i) + " and " + std::to_string(j) + ")";
      }
    }
  }
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double turn = cross(poly[(i + 1) % n] - poly[i], poly[(i + 2) % n] - poly[(i + 1) % n]);
    const int s = turn > 0.0 ? 1 : turn < 0.0 ? -1 : 0;
    if (s == 0)
      return "corner " + std::to_string((i + 1) % n) + " lies on a line with its neighbours";
    if (sign != 0 && s != sign) return "is not convex (corner " + std::to_string((i + 1) % n) + ")";
    sign = s;
  }
  return {};
}

// whether two convex polygons share area (separating axis test; touching
// edges are no overlap)
bool convex_overlap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  for (const auto* poly : {&a, &b}) {
    for (std::size_t i = 0; i < poly->size(); ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const Eigen::Vector2d axis(-e.y(), e.x());
      double lo_a = INFINITY, hi_a = -INFINITY, lo_b = INFINITY, hi_b = -INFINITY;
      for (const auto& v : a)
        lo_a = std::min(lo_a, v.dot(axis)), hi_a = std::max(hi_a, v.dot(axis));
      for (const auto& v : b)
        lo_b = std::min(lo_b, v.dot(axis)), hi_b = std::max(hi_b, v.dot(axis));
      if (hi_a <= lo_b || hi_b <= lo_a) return false;
    }
  }
  return true;
}

bool same_corners(std::vector<Eigen::Vector2d> a, std::vector<Eigen::Vector2d> b) {
  const auto less = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  return a == b;
}

void read_pits(const JsonInput& in, const json& list, Level& level) {
  if (!list.is_array()) in.fail_at("pits", "expected a list");
  if (list.size() > static_cast<std::size_t>(kMaxPits)) {
    in.fail_at("pits", "at most " + std::to_string(kMaxPits) + " pits (got " +
                           std::to_string(list.size()) + ")");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string f = "pits[" + std::to_string(i) + "]";
    in.check_keys(list[i], f, {"polygon_u", "entrance_edge"});
    if (!list[i].contains("polygon_u")) in.fail_at(f + ".polygon_u", "missing");
    const json& poly = list[i]["polygon_u"];
    if (!poly.is_array()) in.fail_at(f + ".polygon_u", "expected a list of [x, z]");
    if (poly.size() < 3 || poly.size() > static_cast<std::size_t>(kMaxPitCorners)) {
      in.fail_at(f + ".polygon_u", "needs 3 to " + std::to_string(kMaxPitCorners) +
                                       " corners (got " + std::to_string(poly.size()) + ")");
    }
    Pit pit;
    for (std::size_t c = 0; c < poly.size(); ++c) {
      pit.polygon_u.push_back(
          in.vec2(poly[c], f + ".polygon_u[" + std::to_string(c) + "]", R::kPosition_u));
    }
    if (const std::string bad = polygon_problem(pit.polygon_u); !bad.empty())
      in.fail_at(f + ".polygon_u", bad);
    if (!list[i].contains("entrance_edge"))
      in.fail_at(f + ".entrance_edge", "missing: a pit needs an entrance");
    const auto n = static_cast<std::int64_t>(pit.polygon_u.size());
    pit.entrance_edge =
        static_cast<int>(in.integer(list[i]["entrance_edge"], f + ".entrance_edge", 0, n - 1));
    for (std::size_t j = 0; j < level.pits.size(); ++j) {
      const std::string other = "pits[" + std::to_string(j) + "]";
      if (same_corners(pit.polygon_u, level.pits[j].polygon_u))
        in.fail_at(f + ".polygon_u", "is the same pit as " + other);
      if (convex_overlap(pit.polygon_u, level.pits[j].polygon_u))
        in.fail_at(f + ".polygon_u", "overlaps " + other);
    }
    level.pits.push_back(pit);
  }
}

void read_via_points(const JsonInput& in, const json& list, Level& level) {
  if (!list.is_array()) in.fail_at("via_points", "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string f = "via_points[" + std::to_string(i) + "]";
    if (!list[i].is_array() || list[i].size() != 3)
      in.fail_at(f, "expected 3 points: entrance, target, exit");
    std::array<Eigen::Vector2d, 3> p;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string pf = f + "[" + std::to_string(k) + "]";
      p[k] = in.vec2(list[i][k], pf, R::kPosition_u);
      if (std::abs(p[k].x()) > level.width_u / 2.0 || std::abs(p[k].y()) > level.depth_u / 2.0)
        in.fail_at(pf, "lies outside the board");
    }
    level.via_points.push_back({p[0], p[1], p[2]});
  }
}

// the most explicit trial orders a level may list
// risk: more is a generated file gone wrong; the thesis's sessions had 8-12 trials
constexpr std::size_t kMaxTrialOrders = 1000;

std::vector<int> read_one_order(const JsonInput& in, const json& list, const std::string& field) {
  if (!list.is_array()) in.fail_at(field, "expected a list of target numbers");
  if (list.size() > static_cast<std::size_t>(kMaxTargets))
    in.fail_at(field, "names more targets than a level can have");
  std::vector<int> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(static_cast<int>(
        in.integer(list[i], field + "[" + std::to_string(i) + "]", 0, kMaxTargets - 1)));
  }
  return out;
}

void read_order(const JsonInput& in, const json& order, Level& level) {
  in.check_keys(order, "order", {"first", "trials"});
  if (order.contains("first"))
    level.first_order = read_one_order(in, order["first"], "order.first");
  if (order.contains("trials")) {
    const json& t = order["trials"];
    if (!t.is_array() || t.empty()) in.fail_at("order.trials", "expected a list of orders");
    if (t.size() > kMaxTrialOrders)
      in.fail_at("order.trials", "at most " + std::to_string(kMaxTrialOrders) + " orders");
    for (std::size_t i = 0; i < t.size(); ++i)
      level.orders.push_back(read_one_order(in, t[i], "order.trials[" + std::to_string(i) + "]"));
  }
}

void check_order(const JsonInput& in, const std::vector<int>& order, const std::string& field,
                 std::size_t n) {
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (const int i : order) {
    if (i < 0 || static_cast<std::size_t>(i) >= n) {
      in.fail_at(field,
                 "names target " + std::to_string(i) + ", but there are " + std::to_string(n));
    }
  }
  if (sorted.size() != n || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    in.fail_at(field, "must name every target exactly once");
  }
}

bool inside_board(const Level& l, const Eigen::Vector2d& p, double clearance) {
  return std::abs(p.x()) + clearance <= l.width_u / 2.0 &&
         std::abs(p.y()) + clearance <= l.depth_u / 2.0;
}

void check_geometry(const JsonInput& in, const Level& level, bool drawn) {
  const auto& cs = level.cylinders;
  // a drawn cylinder has no line of its own: blame random_cylinders
  const auto name = [&](std::size_t i) {
    return drawn ? std::string("random_cylinders") : "cylinders[" + std::to_string(i) + "]";
  };
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const std::string f = name(i);
    if (!inside_board(level, cs[i].centre_u, cs[i].radius_u))
      in.fail_at(f, "lies outside the board");
    for (std::size_t j = 0; j < i; ++j) {
      if ((cs[i].centre_u - cs[j].centre_u).norm() < cs[i].radius_u + cs[j].radius_u) {
        in.fail_at(f, "overlaps cylinders[" + std::to_string(j) + "]");
      }
    }
    for (std::size_t p = 0; p < level.pits.size(); ++p) {
      if (disc_overlaps(level.pits[p].polygon_u, cs[i].centre_u, cs[i].radius_u))
        in.fail_at("pits[" + std::to_string(p) + "].polygon_u", "lies over the target " + f);
    }
  }
  for (std::size_t i = 0; i < level.pits.size(); ++i) {
    const std::string f = "pits[" + std::to_string(i) + "].polygon_u";
    for (const Eigen::Vector2d& v : level.pits[i].polygon_u) {
      if (!inside_board(level, v, 0.0)) in.fail_at(f, "lies outside the board");
    }
    if (disc_overlaps(level.pits[i].polygon_u, level.ball_start_u, level.ball_radius_u))
      in.fail_at(f, "lies under the ball's start (ball.start_u)");
  }
  if (!inside_board(level, level.ball_start_u, level.ball_radius_u))
    in.fail_at("ball.start_u", "lies outside the board");
  for (std::size_t i = 0; i < cs.size(); ++i) {
    if ((cs[i].centre_u - level.ball_start_u).norm() < cs[i].radius_u + level.ball_radius_u)
      in.fail_at("ball.start_u", "the ball starts on " + name(i));
  }
}

void check_targets(const JsonInput& in, const Level& level) {
  const std::size_t n = level.cylinders.size();
  if (n == 0) in.fail_at("cylinders", "a level needs at least one cylinder");
  if (level.version == GameVersion::kModified && level.via_points.size() != n) {
    in.fail_at("via_points", "every target needs its 3 via points (" +
                                 std::to_string(level.via_points.size()) + " given for " +
                                 std::to_string(n) + " cylinders)");
  }
  if (!level.first_order.empty()) check_order(in, level.first_order, "order.first", n);
  for (std::size_t i = 0; i < level.orders.size(); ++i)
    check_order(in, level.orders[i], "order.trials[" + std::to_string(i) + "]", n);
}

// a level that lists its cylinders: each solid one the ball can reach
void check_reachable(const JsonInput& in, const Level& level) {
  const int i = first_unreachable(level);
  if (i < 0) return;
  in.fail_at("cylinders[" + std::to_string(i) + "]",
             "the ball cannot roll from its start to it: the other cylinders and the board's "
             "edges wall it in, or leave only gaps narrower than the ball plus " +
                 describe(haptics::kSqueezeClearance_u) + " u each side (" +
                 describe(2.0 * (level.ball_radius_u + haptics::kSqueezeClearance_u)) + " u)");
}

void derive_pit_points(Level& level) {
  for (Pit& pit : level.pits) {
    const std::size_t n = pit.polygon_u.size(), e = static_cast<std::size_t>(pit.entrance_edge);
    const Eigen::Vector2d a = pit.polygon_u[e], b = pit.polygon_u[(e + 1) % n];
    pit.entrance_u = (a + b) / 2.0;
    const Eigen::Vector2d centroid =
        std::accumulate(pit.polygon_u.begin(), pit.polygon_u.end(), Eigen::Vector2d(0, 0)) /
        static_cast<double>(n);
    const Eigen::Vector2d outward = (pit.entrance_u - centroid).normalized();
    pit.escape_u = pit.entrance_u + 2.0 * level.ball_radius_u * outward;
  }
}

GameVersion read_version(const JsonInput& in, const json& root) {
  if (!root.contains("game")) in.fail("game", "missing: original or modified", 1);
  const std::string g = in.string(root["game"], "game");
  if (g != "original" && g != "modified")
    in.fail_at("game", "expected original or modified, got " + quote(g));
  return g == "original" ? GameVersion::kOriginal : GameVersion::kModified;
}

}  // namespace

Level parse_level(const std::string& text, const std::string& path, std::uint64_t seed) {
  const JsonInput in(text, path);
  const json& root = in.root();
  in.check_keys(root, "",
                {"name", "game", "board", "ball", "cylinders", "random_cylinders", "pits",
                 "via_points", "order"});
  Level level;
  level.source = path;
  level.version = read_version(in, root);
  level.name = root.contains("name") ? in.string(root["name"], "name") : path;
  read_board(in, root, level);
  if (root.contains("cylinders") == root.contains("random_cylinders")) {
    in.fail_at("cylinders", "give either cylinders or random_cylinders");
  }
  // pits first: random cylinders are drawn off them
  if (root.contains("pits")) read_pits(in, root["pits"], level);
  if (root.contains("cylinders"))
    read_cylinders(in, root["cylinders"], level);
  else
    draw_cylinders(in, root["random_cylinders"], level, seed);
  if (root.contains("via_points")) read_via_points(in, root["via_points"], level);
  if (root.contains("order")) read_order(in, root["order"], level);
  check_geometry(in, level, root.contains("random_cylinders"));
  check_targets(in, level);
  if (root.contains("cylinders")) check_reachable(in, level);
  derive_pit_points(level);
  return level;
}

std::size_t solid_obstacles(const std::vector<physics::Cylinder>& cylinders,
                            std::array<player::ViewObstacle, player::kViewMaxObstacles>& out) {
  std::size_t n = 0;
  for (const physics::Cylinder& c : cylinders) {
    if (c.sensor || n == out.size()) continue;
    out[n++] = {c.centre_u, c.radius_u};
  }
  return n;
}

Level load_level(const std::string& path, std::uint64_t seed) {
  return parse_level(read_text_file(path), path, seed);
}

std::string default_level_path(GameVersion version) {
  return assets_dir() + "/levels/" + std::string(to_string(version)) + ".json";
}

std::vector<int> trial_order(const Level& level, int trial, std::uint64_t seed) {
  if (!level.orders.empty())
    return level.orders[static_cast<std::size_t>(trial) % level.orders.size()];
  std::vector<int> base = level.first_order;
  if (base.empty()) {
    base.resize(level.cylinders.size());
    std::iota(base.begin(), base.end(), 0);
  }
  // each block of n trials starts once at every target, in a seeded order;
  // every other trial runs the circuit the other way round
  const std::size_t n = base.size(), block = static_cast<std::size_t>(trial) / n;
  std::vector<std::size_t> starts(n);
  std::iota(starts.begin(), starts.end(), 0);
  SplitMix64 rng(seed ^ (0x6f72646572ull + block));  // "order", one stream per block
  for (std::size_t i = n - 1; i > 0; --i) std::swap(starts[i], starts[rng.below(i + 1)]);
  std::rotate(base.begin(),
              base.begin() + static_cast<long>(starts[static_cast<std::size_t>(trial) % n]),
              base.end());
  if (trial % 2 == 1) std::reverse(base.begin() + 1, base.end());
  return base;
}

void apply_level(const Level& level, ModelParams& params) {
  params.version = level.version;
  params.board.width_u = level.width_u;
  params.board.depth_u = level.depth_u;
  params.board.ball_radius_u = level.ball_radius_u;
  params.board.ball_mass_kg = level.ball_mass_kg;
  params.board.ball_start_u = level.ball_start_u;
  params.board.cylinders = level.cylinders;
  params.board.gates.clear();
  for (const Pit& pit : level.pits)
    params.board.gates.push_back({pit.polygon_u, pit.entrance_edge});
  finish_params(params);
}

void take_board(const physics::BoardParams& board, Level& level) {
  level.width_u = board.width_u;
  level.depth_u = board.depth_u;
  level.ball_radius_u = board.ball_radius_u;
  level.ball_mass_kg = board.ball_mass_kg;
  level.ball_start_u = board.ball_start_u;
  derive_pit_points(level);
}

}  // namespace hb::game
