#include "render/gl_draw.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/polygon.h"

namespace hb::render::gl_draw {
namespace {

constexpr int kDiscSegments = 48;
// overlay drawn this far above the top surface, clear of z-fighting
constexpr double kOverlayLift_u = 0.15;

void vertex_u(const Eigen::Vector2d& p, double y_u) {
  glVertex3d(p.x(), y_u, p.y());
}

Eigen::Vector2d on_circle(const Eigen::Vector2d& c, double r, int k) {
  const double a = 2.0 * std::numbers::pi * k / kDiscSegments;
  return c + r * Eigen::Vector2d(std::cos(a), std::sin(a));
}

// the direction into the polygon from the edge a -> b
Eigen::Vector2d inward_normal(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double area2) {
  const Eigen::Vector2d e = (b - a).normalized();
  const Eigen::Vector2d left(-e.y(), e.x());
  return area2 >= 0 ? left : Eigen::Vector2d(-left);
}

void arrow_head(const OverlayArrow& a, double board_size_u) {
  const Eigen::Vector2d d = a.to_u - a.from_u;
  const double length_u = d.norm();
  if (length_u < 1e-9) return;
  const double head_u = std::clamp(0.3 * length_u, 0.01 * board_size_u, 0.04 * board_size_u);
  const Eigen::Vector2d dir = d / length_u;
  const Eigen::Vector2d side(-dir.y(), dir.x());
  const Eigen::Vector2d base = a.to_u - head_u * dir;
  glBegin(GL_TRIANGLES);
  vertex_u(a.to_u, kOverlayLift_u);
  vertex_u(base + 0.5 * head_u * side, kOverlayLift_u);
  vertex_u(base - 0.5 * head_u * side, kOverlayLift_u);
  glEnd();
}

void line(const Eigen::Vector2d& from_u, const Eigen::Vector2d& to_u, float width_px) {
  glLineWidth(width_px);
  glBegin(GL_LINES);
  vertex_u(from_u, kOverlayLift_u);
  vertex_u(to_u, kOverlayLift_u);
  glEnd();
}

}  // namespace

void set_colour(Color c, float alpha) {
  glColor4f(c.r, c.g, c.b, alpha);
}

void soft_disc(const Eigen::Vector2d& centre_u, double radius_u, double y_u, float alpha) {
  glBegin(GL_TRIANGLE_FAN);
  glColor4f(0.0f, 0.0f, 0.0f, alpha);
  vertex_u(centre_u, y_u);
  glColor4f(0.0f, 0.0f, 0.0f, 0.0f);
  for (int k = 0; k <= kDiscSegments; ++k) vertex_u(on_circle(centre_u, radius_u, k), y_u);
  glEnd();
}

void flat_disc(const Eigen::Vector2d& centre_u, double radius_u, double y_u, Color c) {
  set_colour(c);
  glBegin(GL_TRIANGLE_FAN);
  vertex_u(centre_u, y_u);
  for (int k = 0; k <= kDiscSegments; ++k) vertex_u(on_circle(centre_u, radius_u, k), y_u);
  glEnd();
}

void pit_opening(const Pit& pit) {
  glBegin(GL_TRIANGLES);
  for (const auto& t : triangulate(pit.outline_u)) {
    for (std::size_t i : t) vertex_u(pit.outline_u[i], 0.0);
  }
  glEnd();
}

void pit_recess(const Pit& pit, double depth_u, Color colour) {
  const auto& pts = pit.outline_u;
  set_colour(colour);
  glBegin(GL_TRIANGLES);
  glNormal3d(0, 1, 0);
  for (const auto& t : triangulate(pts)) {
    for (std::size_t i : t) vertex_u(pts[i], -depth_u);
  }
  glEnd();
  const double area2 = signed_area2(pts);
  glBegin(GL_QUADS);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d& a = pts[i];
    const Eigen::Vector2d& b = pts[(i + 1) % pts.size()];
    if ((b - a).norm() < 1e-12) continue;
    const Eigen::Vector2d n = inward_normal(a, b, area2);
    glNormal3d(n.x(), 0.0, n.y());
    vertex_u(a, 0.0);
    vertex_u(b, 0.0);
    vertex_u(b, -depth_u);
    vertex_u(a, -depth_u);
  }
  glEnd();
}

void overlay(const ResearchOverlay& o, double board_size_u) {
  for (const OverlaySegment& s : o.segments) {
    set_colour(s.colour);
    line(s.from_u, s.to_u, s.width_px);
  }
  for (const OverlayArrow& a : o.arrows) {
    set_colour(a.colour);
    line(a.from_u, a.to_u, a.width_px);
    arrow_head(a, board_size_u);
  }
  for (const OverlayPoint& p : o.points) {
    flat_disc(p.position_u, p.radius_u * 1.2, kOverlayLift_u, kBlack);
    flat_disc(p.position_u, p.radius_u, kOverlayLift_u, p.colour);
  }
  glLineWidth(1.0f);
}

}  // namespace hb::render::gl_draw
