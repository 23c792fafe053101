#pragma once
// Standard normal draws for drawing subjects (personas.cpp, population.cpp):
// the second of each Box-Muller pair is kept for the next draw.

#include <array>
#include <cstdint>

#include "game/player/personas.h"

namespace hb::game::player {

class Normals {
 public:
  explicit Normals(std::uint64_t seed) noexcept : rng_(seed) {}

  double next() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const std::array<double, 2> pair = rng_.gaussian_pair();
    spare_ = pair[1];
    has_spare_ = true;
    return pair[0];
  }
  std::uint64_t bits() noexcept { return rng_.next(); }

 private:
  PlayerRandom rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace hb::game::player
