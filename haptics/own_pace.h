#pragma once
// A person's own pace toward what it aims at, for any task (the board game's
// simulated player; later the table task's partner): the speed it has seen
// the task's object make while it led, and whether the object keeps it now.
// With the route planner (path_planner.h) this is the intention a partner
// brings: its own way and its own speed. docs/simulated-player.md ("Pace").

#include <Eigen/Core>

namespace hb::haptics {

// how an object moves against the way a person wants it: toward the aim,
// and across it; at_aim when the aim is where the object is
struct Heading {
  double along_u_per_s = 0.0;
  double sideways_u_per_s = 0.0;
  bool at_aim = false;
};

Heading heading_of(const Eigen::Vector2d& position_u, const Eigen::Vector2d& velocity_u_per_s,
                   const Eigen::Vector2d& aim_u) noexcept;

// whether the object goes the person's way: toward the aim faster than
// least_u_per_s, and more toward it than across
bool going_its_way(const Heading& heading, double least_u_per_s) noexcept;

struct PaceParams {
  // the share of its pace a person wants the object to keep
  double share = 0.8;
  // slower than this is no progress at all; the pace starts here
  double least_u_per_s = 1.5;
  // the pace's weight per tick of leading: 1 - exp(-dt / memory)
  double alpha = 0.0;
};

// memory_s: how much leading the pace averages over
PaceParams pace_params(double share, double least_u_per_s, double memory_s, double dt_s) noexcept;

struct PaceState {
  double u_per_s = 1.5;
};

// one tick of leading: while the object heads its way (more toward the aim
// than across) the pace moves toward its speed along the way
void learn_pace(const PaceParams& params, PaceState& state, const Heading& heading) noexcept;

// the speed it wants the object to keep now: its share of the pace, at least
// least_u_per_s
double wanted_speed(const PaceParams& params, const PaceState& state) noexcept;

}  // namespace hb::haptics
