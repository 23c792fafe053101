#pragma once
// Whether a point lies inside a polygon: the one even-odd test of the game's
// falls into pits (game/rules.cpp), the level's layout checks and the
// simulated player's view of the pits.

#include <cstddef>
#include <span>

#include <Eigen/Core>

namespace hb::haptics {

// even-odd rule; a point on an edge may count either way
inline bool inside_polygon(std::span<const Eigen::Vector2d> poly,
                           const Eigen::Vector2d& p) noexcept {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace hb::haptics
