#pragma once
// Triangulation of the simple polygons that outline pits.

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace hb::render {

// twice the signed area; positive when the outline turns from +x toward +z
double signed_area2(const std::vector<Eigen::Vector2d>& outline);

// ear clipping: n - 2 triangles of indices into `outline` for a simple polygon
// (convex or concave, either orientation); empty for fewer than 3 points
std::vector<std::array<std::size_t, 3>> triangulate(const std::vector<Eigen::Vector2d>& outline);

}  // namespace hb::render
