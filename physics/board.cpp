#include "physics/board.h"

#include <cstdint>
#include <numbers>

#include <box2d/box2d.h>

namespace hb::physics {
namespace {

b2Vec2 to_b2(const Eigen::Vector2d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y())};
}

Eigen::Vector2d from_b2(const b2Vec2& v) {
  return {v.x, v.y};
}

}  // namespace

// Disables every contact with the walls of an open gate before Box2D solves
// it (Box2D's PreSolve hook, as for one-way platforms). A gate's fixtures
// carry the gate's index + 1 as user data.
class Board::GateFilter final : public b2ContactListener {
 public:
  explicit GateFilter(const std::vector<char>& closed) : closed_(closed) {}
  void PreSolve(b2Contact* contact, const b2Manifold*) override {
    for (b2Fixture* f : {contact->GetFixtureA(), contact->GetFixtureB()}) {
      const std::uintptr_t tag = f->GetUserData().pointer;
      if (tag != 0 && closed_[tag - 1] == 0) contact->SetEnabled(false);
    }
  }

 private:
  const std::vector<char>& closed_;
};

Board::Board(const BoardParams& params)
    : world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      velocity_iterations_(params.velocity_iterations),
      position_iterations_(params.position_iterations) {
  // the ball must never fall asleep: it is driven by springs every tick
  world_->SetAllowSleeping(false);
  add_walls(params);
  add_ball(params);
  add_cylinders(params);
  add_obstacles(params);
  add_gates(params);
  warm_contact_blocks();
  ball_.position_u = params.ball_start_u;
}

// Box2D's block allocator takes a chunk from malloc the first time a block
// of a size is asked for: the first contact of each kind (ball on wall,
// cylinder, obstacle, pit edge) would allocate inside the 1 kHz step. One
// contact of every kind, made here far off the board by a step of zero
// length (no body moves) and destroyed, leaves those blocks on the
// allocator's free lists (tests/game/servo_allocation_test.cpp)
void Board::warm_contact_blocks() {
  const b2Vec2 far(1.0e4f, 1.0e4f);
  b2BodyDef moving;
  moving.type = b2_dynamicBody;
  moving.position = far;
  b2Body* probe = world_->CreateBody(&moving);
  b2CircleShape circle;
  circle.m_radius = 1.0f;
  probe->CreateFixture(&circle, 1.0f);
  b2BodyDef fixed;
  fixed.position = far;
  b2Body* target = world_->CreateBody(&fixed);
  target->CreateFixture(&circle, 0.0f);
  b2PolygonShape box;
  box.SetAsBox(0.5f, 0.5f);
  target->CreateFixture(&box, 0.0f);
  b2EdgeShape edge;
  edge.SetTwoSided(b2Vec2(-1.0f, 0.0f), b2Vec2(1.0f, 0.0f));  // body-local, as the others
  target->CreateFixture(&edge, 0.0f);
  world_->Step(0.0f, velocity_iterations_, position_iterations_);
  world_->DestroyBody(probe);
  world_->DestroyBody(target);
}

Board::~Board() = default;
Board::Board(Board&&) noexcept = default;
Board& Board::operator=(Board&&) noexcept = default;

void Board::add_walls(const BoardParams& params) {
  b2BodyDef def;
  b2Body* walls = world_->CreateBody(&def);
  const double hw = params.width_u / 2.0, hd = params.depth_u / 2.0;
  const double t = params.wall_thickness_u / 2.0;
  struct Box {
    double cx, cz, hx, hz;
  };
  // each wall's inner face lies exactly on the board edge
  const Box boxes[] = {{-hw - t, 0.0, t, hd + 2 * t},
                       {hw + t, 0.0, t, hd + 2 * t},
                       {0.0, -hd - t, hw + 2 * t, t},
                       {0.0, hd + t, hw + 2 * t, t}};
  for (const Box& b : boxes) {
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(b.hx), static_cast<float>(b.hz),
                   b2Vec2(static_cast<float>(b.cx), static_cast<float>(b.cz)), 0.0f);
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.restitution = static_cast<float>(params.restitution);
    fixture.friction = static_cast<float>(params.friction);
    walls->CreateFixture(&fixture);
  }
}

void Board::add_ball(const BoardParams& params) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = to_b2(params.ball_start_u);
  def.bullet = true;         // continuous collision against thin geometry
  def.linearDamping = 0.0f;  // all damping comes from the NIP-ball damper
  def.fixedRotation = true;  // a top-down ball: its spin plays no part
  ball_body_ = world_->CreateBody(&def);
  b2CircleShape shape;
  shape.m_radius = static_cast<float>(params.ball_radius_u);
  const double area = std::numbers::pi * params.ball_radius_u * params.ball_radius_u;
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = static_cast<float>(params.ball_mass_kg / area);
  fixture.restitution = static_cast<float>(params.restitution);
  fixture.friction = static_cast<float>(params.friction);
  ball_body_->CreateFixture(&fixture);
}

void Board::add_cylinders(const BoardParams& params) {
  for (const Cylinder& c : params.cylinders) {
    b2BodyDef def;
    def.position = to_b2(c.centre_u);
    b2Body* body = world_->CreateBody(&def);
    b2CircleShape shape;
    shape.m_radius = static_cast<float>(c.radius_u);
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.isSensor = c.sensor;
    fixture.restitution = static_cast<float>(params.restitution);
    fixture.friction = static_cast<float>(params.friction);
    body->CreateFixture(&fixture);
    cylinder_bodies_.push_back(body);
  }
}

void Board::add_obstacles(const BoardParams& params) {
  for (const Polygon& p : params.obstacles) {
    b2Vec2 points[b2_maxPolygonVertices];
    const int n = static_cast<int>(p.vertices_u.size());
    for (int i = 0; i < n; ++i) points[i] = to_b2(p.vertices_u[static_cast<std::size_t>(i)]);
    b2PolygonShape shape;
    shape.Set(points, n);
    b2BodyDef def;
    b2Body* body = world_->CreateBody(&def);
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.restitution = static_cast<float>(params.restitution);
    fixture.friction = static_cast<float>(params.friction);
    body->CreateFixture(&fixture);
  }
}

void Board::add_gates(const BoardParams& params) {
  gates_closed_ = std::make_unique<std::vector<char>>(params.gates.size(), 0);
  gate_filter_ = std::make_unique<GateFilter>(*gates_closed_);
  world_->SetContactListener(gate_filter_.get());
  for (std::size_t g = 0; g < params.gates.size(); ++g) {
    const auto& poly = params.gates[g].polygon_u;
    b2BodyDef def;
    b2Body* body = world_->CreateBody(&def);
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (static_cast<int>(i) == params.gates[g].open_edge) continue;
      b2EdgeShape edge;
      edge.SetTwoSided(to_b2(poly[i]), to_b2(poly[(i + 1) % n]));
      b2FixtureDef fixture;
      fixture.shape = &edge;
      fixture.restitution = static_cast<float>(params.restitution);
      fixture.friction = static_cast<float>(params.friction);
      fixture.userData.pointer = g + 1;
      body->CreateFixture(&fixture);
    }
  }
}

void Board::set_gate_closed(std::size_t gate, bool closed) noexcept {
  if (gate < gates_closed_->size()) (*gates_closed_)[gate] = closed ? 1 : 0;
}

bool Board::gate_closed(std::size_t gate) const noexcept {
  return gate < gates_closed_->size() && (*gates_closed_)[gate] != 0;
}

bool Board::ball_touches_cylinder(std::size_t i) const noexcept {
  const b2Body* cylinder = cylinder_body(i);
  for (const b2ContactEdge* e = ball_body_->GetContactList(); e != nullptr; e = e->next) {
    if (e->other == cylinder && e->contact->IsTouching()) return true;
  }
  return false;
}

void Board::step(const Eigen::Vector2d& force_N, double dt_s) noexcept {
  const Eigen::Vector2d v_before = from_b2(ball_body_->GetLinearVelocity());
  ball_body_->ApplyForceToCenter(to_b2(force_N), true);
  world_->Step(static_cast<float>(dt_s), velocity_iterations_, position_iterations_);
  ball_.position_u = from_b2(ball_body_->GetPosition());
  ball_.velocity_u_per_s = from_b2(ball_body_->GetLinearVelocity());
  ball_.acceleration_u_per_s2 = (ball_.velocity_u_per_s - v_before) / dt_s;
}

double Board::ball_mass_kg() const noexcept {
  return ball_body_->GetMass();
}

b2Body* Board::cylinder_body(std::size_t i) const noexcept {
  return i < cylinder_bodies_.size() ? cylinder_bodies_[i] : nullptr;
}

}  // namespace hb::physics
