#include "render/polygon.h"

#include <algorithm>

namespace hb::render {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// on the boundary counts as inside: a reflex vertex touching the diagonal blocks the ear
bool inside_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::Vector2d& c) {
  if (p == a || p == b || p == c) return false;
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

// an ear: a convex corner whose triangle holds no other remaining vertex
bool is_ear(const std::vector<Eigen::Vector2d>& pts, const std::vector<std::size_t>& ring,
            std::size_t i) {
  const std::size_t n = ring.size();
  const Eigen::Vector2d& a = pts[ring[(i + n - 1) % n]];
  const Eigen::Vector2d& b = pts[ring[i]];
  const Eigen::Vector2d& c = pts[ring[(i + 1) % n]];
  if (cross(a, b, c) <= 0) return false;
  for (std::size_t k = 0; k < n; ++k) {
    if (k == i || k == (i + 1) % n || k == (i + n - 1) % n) continue;
    if (inside_triangle(pts[ring[k]], a, b, c)) return false;
  }
  return true;
}

}  // namespace

double signed_area2(const std::vector<Eigen::Vector2d>& outline) {
  double sum = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector2d& a = outline[i];
    const Eigen::Vector2d& b = outline[(i + 1) % outline.size()];
    sum += a.x() * b.y() - b.x() * a.y();
  }
  return sum;
}

std::vector<std::array<std::size_t, 3>> triangulate(const std::vector<Eigen::Vector2d>& outline) {
  std::vector<std::array<std::size_t, 3>> triangles;
  if (outline.size() < 3) return triangles;
  std::vector<std::size_t> ring;
  for (std::size_t i = 0; i < outline.size(); ++i) ring.push_back(i);
  // work on a positively oriented ring so that "convex" means cross > 0
  if (signed_area2(outline) < 0) std::reverse(ring.begin(), ring.end());
  while (ring.size() > 3) {
    std::size_t ear = 0;
    while (ear < ring.size() && !is_ear(outline, ring, ear)) ++ear;
    // degenerate input (collinear or crossing): clip any corner and go on
    if (ear == ring.size()) ear = 0;
    const std::size_t n = ring.size();
    triangles.push_back({ring[(ear + n - 1) % n], ring[ear], ring[(ear + 1) % n]});
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(ear));
  }
  triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

}  // namespace hb::render
