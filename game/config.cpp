#include "game/config.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

#include "game/input_error.h"
#include "game/json_input.h"
#include "game/text_file.h"
#include "haptics/polygon.h"
#include "haptics/segment.h"

namespace hb::game {
namespace {

using nlohmann::json;
namespace R = ranges;

// one configurable parameter: where it lives and what values it may take
struct Field {
  const char* section;
  const char* key;
  // reads the value at `name` of `in` into the parameter, refusing any
  // value out of range (InputError at its line)
  std::function<void(const JsonInput& in, const json&, const std::string& name)> set;
  // empty when the parameter's current value is in range
  std::function<std::string()> check;
};

std::string describe(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string out_of(const Range& r, double v) {
  return "must be " + range_text(r) + " (got " + describe(v) + ")";
}

Field scalar(const char* section, const char* key, double& target, const Range& range) {
  return {
      section, key,
      [&target, range](const JsonInput& in, const json& j, const std::string& name) {
        target = in.number(j, name, range);
      },
      [&target, range]() { return within(target, range) ? std::string() : out_of(range, target); }};
}

// one number (both axes) or [x, z]
Field vector2(const char* section, const char* key, Eigen::Vector2d& target, const Range& range) {
  return {section, key,
          [&target, range](const JsonInput& in, const json& j, const std::string& name) {
            target = j.is_number() ? Eigen::Vector2d::Constant(in.number(j, name, range))
                                   : in.vec2(j, name, range);
          },
          [&target, range]() {
            for (int i = 0; i < 2; ++i) {
              if (!within(target[i], range)) return out_of(range, target[i]);
            }
            return std::string();
          }};
}

// an override that stays unset unless the config names it
Field optional_vector2(const char* section, const char* key, std::optional<Eigen::Vector2d>& target,
                       const Range& range) {
  return {section, key,
          [&target, range](const JsonInput& in, const json& j, const std::string& name) {
            target = j.is_number() ? Eigen::Vector2d::Constant(in.number(j, name, range))
                                   : in.vec2(j, name, range);
          },
          [&target, range]() {
            for (int i = 0; target && i < 2; ++i) {
              if (!within((*target)[i], range)) return out_of(range, (*target)[i]);
            }
            return std::string();
          }};
}

Field optional_scalar(const char* section, const char* key, std::optional<double>& target,
                      const Range& range) {
  return {section, key,
          [&target, range](const JsonInput& in, const json& j, const std::string& name) {
            target = in.number(j, name, range);
          },
          [&target, range]() {
            return !target || within(*target, range) ? std::string() : out_of(range, *target);
          }};
}

Field integer(const char* section, const char* key, int& target, const Range& range) {
  const auto lo = static_cast<std::int64_t>(range.lo), hi = static_cast<std::int64_t>(range.hi);
  return {
      section, key,
      [&target, lo, hi](const JsonInput& in, const json& j, const std::string& name) {
        target = static_cast<int>(in.integer(j, name, lo, hi));
      },
      [&target, range]() { return within(target, range) ? std::string() : out_of(range, target); }};
}

Field boolean(const char* section, const char* key, bool& target) {
  return {section, key,
          [&target](const JsonInput& in, const json& j, const std::string& name) {
            target = in.boolean(j, name);
          },
          []() { return std::string(); }};
}

// the most points of the controller's path
// risk: a longer list is a typo or a generated file gone wrong
constexpr std::size_t kMaxPathPoints = 10000;

Field points(const char* section, const char* key, std::vector<Eigen::Vector2d>& target,
             const Range& range) {
  return {section, key,
          [&target, range](const JsonInput& in, const json& j, const std::string& name) {
            if (!j.is_array()) in.fail_at(name, "expected a list of [x, z]");
            if (j.size() > kMaxPathPoints) {
              in.fail_at(name, "at most " + std::to_string(kMaxPathPoints) + " points (got " +
                                   std::to_string(j.size()) + ")");
            }
            target.clear();
            for (std::size_t i = 0; i < j.size(); ++i) {
              target.push_back(in.vec2(j[i], name + "[" + std::to_string(i) + "]", range));
            }
          },
          [&target, range]() {
            for (const Eigen::Vector2d& p : target) {
              for (int i = 0; i < 2; ++i) {
                if (!within(p[i], range)) return out_of(range, p[i]);
              }
            }
            return std::string();
          }};
}

// a file path; relative paths are taken from the current folder
Field file_path(const char* section, const char* key, std::string& target) {
  return {section, key,
          [&target](const JsonInput& in, const json& j, const std::string& name) {
            const std::string p = in.string(j, name);
            if (p.empty()) in.fail_at(name, "expected a file path, got an empty string");
            target = std::filesystem::absolute(p).string();
          },
          []() { return std::string(); }};
}

std::vector<Field> fields_of(ModelParams& p) {
  return {
      scalar("board", "width_u", p.board.width_u, R::kBoardSize_u),
      scalar("board", "depth_u", p.board.depth_u, R::kBoardSize_u),
      scalar("board", "ball_radius_u", p.board.ball_radius_u, R::kBallRadius_u),
      scalar("board", "ball_mass_kg", p.board.ball_mass_kg, R::kMass_kg),
      scalar("board", "wall_thickness_u", p.board.wall_thickness_u, R::kWallThickness_u),
      scalar("board", "restitution", p.board.restitution, R::kRestitution),
      scalar("board", "friction", p.board.friction, R::kFriction),
      vector2("board", "ball_start_u", p.board.ball_start_u, R::kPosition_u),
      integer("board", "velocity_iterations", p.board.velocity_iterations, R::kSolverIterations),
      integer("board", "position_iterations", p.board.position_iterations, R::kSolverIterations),
      scalar("tilt", "gravity_m_per_s2", p.tilt.gravity_m_per_s2, R::kGravity_m_per_s2),
      scalar("tilt", "max_tilt_rad", p.tilt.max_tilt_rad, R::kMaxTilt_rad),
      scalar("negotiation", "k_on_N_per_u", p.negotiation.k_on_N_per_u, R::kSpring_N_per_u),
      scalar("negotiation", "d_on_Ns_per_u", p.negotiation.d_on_Ns_per_u, R::kDamper_Ns_per_u),
      scalar("negotiation", "kp_ct_per_s2", p.negotiation.kp_ct_per_s2, R::kControllerKp_per_s2),
      scalar("negotiation", "kd_ct_per_s", p.negotiation.kd_ct_per_s, R::kControllerKd_per_s),
      optional_vector2("stiffness", "k_hn_N_per_u", p.stiffness.k_hn_N_per_u,
                       R::kStiffness_N_per_u),
      optional_vector2("stiffness", "k_cn_N_per_u", p.stiffness.k_cn_N_per_u,
                       R::kStiffness_N_per_u),
      scalar("hand", "mass_kg", p.hand.mass_kg, R::kHandMass_kg),
      scalar("hand", "damping_Ns_per_m", p.hand.damping_Ns_per_m, R::kHandDamping_Ns_per_m),
      scalar("hand", "stiffness_N_per_m", p.hand.stiffness_N_per_m, R::kHandStiffness_N_per_m),
      scalar("hand", "m_per_u", p.hand.m_per_u, R::kMetresPerUnit),
      optional_scalar("controller", "reach_radius_u", p.reach_radius_u, R::kReachRadius_u),
      boolean("controller", "loop", p.path.loop),
      points("controller", "path_u", p.path_points_u, R::kPosition_u),
      file_path("render", "board_mesh", p.picture.board_mesh),
      file_path("render", "ball_mesh", p.picture.ball_mesh),
      file_path("render", "cylinder_mesh", p.picture.cylinder_mesh),
      file_path("render", "half_sphere_mesh", p.picture.half_sphere_mesh),
      file_path("render", "robot_icon_mesh", p.picture.robot_icon_mesh),
      file_path("render", "human_icon_mesh", p.picture.human_icon_mesh),
      file_path("render", "font", p.picture.font),
  };
}

const Field* find_field(const std::vector<Field>& fields, const std::string& section,
                        const std::string& key) {
  for (const Field& f : fields) {
    if (section == f.section && key == f.key) return &f;
  }
  return nullptr;
}

bool has_section(const std::vector<Field>& fields, const std::string& section) {
  for (const Field& f : fields) {
    if (section == f.section) return true;
  }
  return false;
}

std::string joined(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

// whether the ball, its start, and the level's cylinders and pits fit the
// board (a config may change the board after the level was checked): the
// field to blame and why, or an empty field
std::pair<std::string, std::string> board_problem(const ModelParams& p) {
  const double hw = p.board.width_u / 2.0, hd = p.board.depth_u / 2.0;
  const auto inside = [&](const Eigen::Vector2d& c, double r) {
    return std::abs(c.x()) + r <= hw && std::abs(c.y()) + r <= hd;
  };
  if (!inside(Eigen::Vector2d::Zero(), p.board.ball_radius_u))
    return {"board.ball_radius_u", "the ball does not fit the board"};
  if (!inside(p.board.ball_start_u, p.board.ball_radius_u))
    return {"board.ball_start_u", "the ball starts outside the board"};
  for (std::size_t i = 0; i < p.board.cylinders.size(); ++i) {
    if (!inside(p.board.cylinders[i].centre_u, p.board.cylinders[i].radius_u))
      return {"board", "the level's cylinders[" + std::to_string(i) + "] lies outside the board"};
  }
  for (std::size_t i = 0; i < p.board.gates.size(); ++i) {
    for (const Eigen::Vector2d& v : p.board.gates[i].polygon_u) {
      if (!inside(v, 0.0))
        return {"board", "the level's pits[" + std::to_string(i) + "] lies outside the board"};
    }
  }
  // the level's own checks of the ball's start (docs/levels.md), again with
  // the config's ball: not on a cylinder, not over a pit
  const Eigen::Vector2d& start = p.board.ball_start_u;
  const double r = p.board.ball_radius_u;
  for (std::size_t i = 0; i < p.board.cylinders.size(); ++i) {
    const physics::Cylinder& c = p.board.cylinders[i];
    if ((c.centre_u - start).norm() < c.radius_u + r)
      return {"board", "the ball starts on the level's cylinders[" + std::to_string(i) + "]"};
  }
  for (std::size_t i = 0; i < p.board.gates.size(); ++i) {
    const std::vector<Eigen::Vector2d>& poly = p.board.gates[i].polygon_u;
    bool over = haptics::inside_polygon(poly, start);
    for (std::size_t k = 0; k < poly.size() && !over; ++k)
      over = haptics::segment_distance(poly[k], poly[(k + 1) % poly.size()], start) < r;
    if (over) return {"board", "the ball starts over the level's pits[" + std::to_string(i) + "]"};
  }
  return {};
}

}  // namespace

void apply_config_json(const JsonInput& in, const json& doc, const std::string& prefix,
                       ModelParams& params) {
  if (!doc.is_object()) in.fail_at(prefix, "expected a JSON object");
  const std::vector<Field> fields = fields_of(params);
  for (const auto& [section, body] : doc.items()) {
    const std::string s = joined(prefix, section);
    if (!has_section(fields, section)) in.fail_at(s, "unknown section " + quote(section));
    if (!body.is_object()) in.fail_at(s, "expected an object");
    for (const auto& [key, value] : body.items()) {
      const std::string name = s + "." + key;
      const Field* f = find_field(fields, section, key);
      if (f == nullptr) in.fail_at(name, "unknown key " + quote(key));
      f->set(in, value, name);
    }
  }
}

void apply_config_text(const std::string& text, const std::string& path, ModelParams& params) {
  const JsonInput in(text, path);
  apply_config_json(in, in.root(), "", params);
}

void apply_config_file(const std::string& path, ModelParams& params) {
  apply_config_text(read_text_file(path), path, params);
}

void validate_params(const ModelParams& params, const std::string& source) {
  ModelParams copy = params;
  for (const Field& f : fields_of(copy)) {
    if (const std::string bad = f.check(); !bad.empty()) {
      throw InputError(source, 0, std::string(f.section) + "." + f.key, bad);
    }
  }
  if (const auto [field, reason] = board_problem(params); !field.empty()) {
    throw InputError(source, 0, field, reason);
  }
}

}  // namespace hb::game
