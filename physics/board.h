#pragma once
// The board as a top-down Box2D world: walls along the edges, the ball as a
// dynamic circle, cylinders and polygon obstacles as static bodies.
// Board coordinates: origin at the centre, x to the right, z toward the viewer
// (down the screen seen from above); both in board units (u). Box2D's plane
// holds (x, z) as (b2Vec2.x, b2Vec2.y); Box2D's "metre" is one board unit.

#include <memory>
#include <vector>

#include <Eigen/Core>

class b2World;
class b2Body;

namespace hb::physics {

struct Cylinder {
  Eigen::Vector2d centre_u{0.0, 0.0};
  double radius_u = 2.0;
  // a sensor reports contact but does not stop the ball (the modified game's
  // targets, which the ball must sit on)
  bool sensor = false;
};

// a convex polygon, counter-clockwise, at most 8 vertices (Box2D's limit)
struct Polygon {
  std::vector<Eigen::Vector2d> vertices_u;
};

// Walls along a polygon's edges, all but one (the opening), that the game
// closes and opens while the ball is inside: the modified game's pits, which
// imprison the ball until it leaves through the pit's entrance (thesis L472).
struct GatedWalls {
  std::vector<Eigen::Vector2d> polygon_u;
  // edge i runs from vertex i to vertex i+1 (mod n); this one has no wall
  int open_edge = 0;
};

struct BoardParams {
  // thesis Table A.1 (modified version)
  double width_u = 80.0;
  double depth_u = 80.0;
  double ball_radius_u = 1.5;
  // not given for the modified version (SPEC 9); the original's 0.4 kg
  double ball_mass_kg = 0.4;
  // walls sit outside the playing area, so the ball reaches the edge exactly
  double wall_thickness_u = 2.0;
  // bounciness of walls and cylinders; the thesis gives none, a wooden-ish ball
  double restitution = 0.2;
  double friction = 0.1;
  Eigen::Vector2d ball_start_u{0.0, 0.0};
  std::vector<Cylinder> cylinders;
  std::vector<Polygon> obstacles;
  // open at the start; see Board::set_gate_closed
  std::vector<GatedWalls> gates;
  // Box2D solver iterations (its manual's recommended defaults)
  int velocity_iterations = 8;
  int position_iterations = 3;
};

struct BallState {
  Eigen::Vector2d position_u{0.0, 0.0};
  Eigen::Vector2d velocity_u_per_s{0.0, 0.0};
  // (v_after - v_before) / dt over the last step
  Eigen::Vector2d acceleration_u_per_s2{0.0, 0.0};
};

// Owns the b2World. One owner thread (the servo thread) calls step(); nothing
// else touches Box2D.
class Board {
 public:
  explicit Board(const BoardParams& params);
  ~Board();
  Board(const Board&) = delete;
  Board& operator=(const Board&) = delete;
  Board(Board&&) noexcept;
  Board& operator=(Board&&) noexcept;

  // apply force_N at the ball's centre for one step of dt_s and integrate
  void step(const Eigen::Vector2d& force_N, double dt_s) noexcept;

  const BallState& ball() const noexcept { return ball_; }
  double ball_mass_kg() const noexcept;
  b2World& world() noexcept { return *world_; }
  b2Body& ball_body() noexcept { return *ball_body_; }
  // the static body of cylinder i (same order as BoardParams::cylinders)
  b2Body* cylinder_body(std::size_t i) const noexcept;
  // whether the ball touches cylinder i now (for a sensor: overlaps it)
  bool ball_touches_cylinder(std::size_t i) const noexcept;
  // closed walls stop the ball; open ones let it pass
  void set_gate_closed(std::size_t gate, bool closed) noexcept;
  bool gate_closed(std::size_t gate) const noexcept;

 private:
  void add_walls(const BoardParams& params);
  void add_ball(const BoardParams& params);
  void add_cylinders(const BoardParams& params);
  void add_obstacles(const BoardParams& params);
  void add_gates(const BoardParams& params);
  void warm_contact_blocks();
  class GateFilter;

  std::unique_ptr<b2World> world_;
  b2Body* ball_body_ = nullptr;
  std::vector<b2Body*> cylinder_bodies_;
  // one flag per gate; the contact filter reads them
  std::unique_ptr<std::vector<char>> gates_closed_;
  std::unique_ptr<GateFilter> gate_filter_;
  int velocity_iterations_ = 8;
  int position_iterations_ = 3;
  BallState ball_;
};

}  // namespace hb::physics
