#include "game/app/sample_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "game/app/log_csv.h"
#include "game/app/log_source.h"
#include "game/frame_state.h"
#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

using Setter = void (*)(Sample&, double);

// risk: a count beyond this is no log this program wrote; held to it so
// that the cast to int stays defined
constexpr double kMaxWhole = 1e9;

int whole(double v) {
  return static_cast<int>(std::clamp(v, -kMaxWhole, kMaxWhole));
}

// the sample's field of each column; the done mask marks the targets done
// (the current one is the `target` column's)
struct SampleColumn {
  const char* name;
  Setter set;
};

// clang-format off
constexpr SampleColumn kSetters[] = {
    {"t", [](Sample& s, double v) { s.t_s = v; }},
    {"hip_x", [](Sample& s, double v) { s.hip_u.x() = v; }},
    {"hip_z", [](Sample& s, double v) { s.hip_u.y() = v; }},
    {"nip_x", [](Sample& s, double v) { s.nip_u.x() = v; }},
    {"nip_z", [](Sample& s, double v) { s.nip_u.y() = v; }},
    {"cip_x", [](Sample& s, double v) { s.cip_u.x() = v; }},
    {"cip_z", [](Sample& s, double v) { s.cip_u.y() = v; }},
    {"ball_x", [](Sample& s, double v) { s.ball_u.x() = v; }},
    {"ball_z", [](Sample& s, double v) { s.ball_u.y() = v; }},
    {"ball_vx", [](Sample& s, double v) { s.ball_velocity_u_per_s.x() = v; }},
    {"ball_vz", [](Sample& s, double v) { s.ball_velocity_u_per_s.y() = v; }},
    {"f_hip_x", [](Sample& s, double v) { s.f_hip_N.x() = v; }},
    {"f_hip_z", [](Sample& s, double v) { s.f_hip_N.y() = v; }},
    {"f_cip_x", [](Sample& s, double v) { s.f_cip_N.x() = v; }},
    {"f_cip_z", [](Sample& s, double v) { s.f_cip_N.y() = v; }},
    {"f_ball_x", [](Sample& s, double v) { s.f_ball_N.x() = v; }},
    {"f_ball_z", [](Sample& s, double v) { s.f_ball_N.y() = v; }},
    {"k_hn_x", [](Sample& s, double v) { s.stiffness.k_hn_N_per_u.x() = v; }},
    {"k_hn_z", [](Sample& s, double v) { s.stiffness.k_hn_N_per_u.y() = v; }},
    {"k_cn_x", [](Sample& s, double v) { s.stiffness.k_cn_N_per_u.x() = v; }},
    {"k_cn_z", [](Sample& s, double v) { s.stiffness.k_cn_N_per_u.y() = v; }},
    {"tilt_x", [](Sample& s, double v) { s.tilt_rad.x() = v; }},
    {"tilt_z", [](Sample& s, double v) { s.tilt_rad.y() = v; }},
    {"path_x", [](Sample& s, double v) { s.path_point_u.x() = v; }},
    {"path_z", [](Sample& s, double v) { s.path_point_u.y() = v; }},
    {"trial", [](Sample& s, double v) { s.game.trial = whole(v); }},
    {"target", [](Sample& s, double v) { s.game.target = whole(v); }},
    {"collected", [](Sample& s, double v) { s.game.collected = whole(v); }},
    {"countdown", [](Sample& s, double v) { s.game.countdown = whole(v); }},
    {"in_pit", [](Sample& s, double v) { s.game.in_pit = whole(v); }},
    {"faults", [](Sample& s, double v) { s.game.faults = whole(v); }},
    {"done_mask", [](Sample& s, double v) {
       const auto mask = static_cast<std::uint32_t>(v);
       for (std::size_t i = 0; i < s.game.targets.size(); ++i) {
         if ((mask >> i) & 1U) s.game.targets[i] = TargetState::kDone;
       }
     }},
    {"role_x", [](Sample& s, double v) { s.roles.state[0] = static_cast<std::uint8_t>(v); }},
    {"role_z", [](Sample& s, double v) { s.roles.state[1] = static_cast<std::uint8_t>(v); }},
    {"tau_l_x", [](Sample& s, double v) { s.roles.tau_low_N.x() = v; }},
    {"tau_l_z", [](Sample& s, double v) { s.roles.tau_low_N.y() = v; }},
    {"tau_u_x", [](Sample& s, double v) { s.roles.tau_high_N.x() = v; }},
    {"tau_u_z", [](Sample& s, double v) { s.roles.tau_high_N.y() = v; }},
    {"below_x", [](Sample& s, double v) { s.roles.fraction_below.x() = v; }},
    {"below_z", [](Sample& s, double v) { s.roles.fraction_below.y() = v; }},
    {"above_x", [](Sample& s, double v) { s.roles.fraction_above.x() = v; }},
    {"above_z", [](Sample& s, double v) { s.roles.fraction_above.y() = v; }},
    {"calibrating", [](Sample& s, double v) { s.roles.calibrating = v != 0.0; }},
    {"cue_y", [](Sample& s, double v) { s.roles.cue_y_N = v; }},
    {"f_out_x", [](Sample& s, double v) { s.roles.f_out_N.x() = v; }},
    {"f_out_y", [](Sample& s, double v) { s.roles.f_out_N.y() = v; }},
    {"f_out_z", [](Sample& s, double v) { s.roles.f_out_N.z() = v; }},
    {"icon_robot", [](Sample& s, double v) { s.roles.icon_robot = v; }},
    {"icon_human", [](Sample& s, double v) { s.roles.icon_human = v; }},
};
// clang-format on

Setter setter_of(std::string_view name) noexcept {
  for (const SampleColumn& c : kSetters) {
    if (name == c.name) return c.set;
  }
  return nullptr;
}

// a log column, its setter and where the log's header puts it
struct Bound {
  const LogColumn* column;
  Setter set;
  std::size_t index;
};

std::vector<Bound> bind_columns(std::string_view header, const std::string& path) {
  std::unordered_map<std::string, std::size_t> at;
  const auto names = split(header, ',');
  for (std::size_t i = 0; i < names.size(); ++i) at[std::string(trim(names[i]))] = i;
  std::vector<Bound> out;
  for (const LogColumn& c : log_columns()) {
    const Setter set = setter_of(c.name);
    if (set == nullptr) continue;
    const auto it = at.find(c.name);
    if (it == at.end()) throw InputError(path, 1, c.name, "column missing from the log");
    out.push_back({&c, set, it->second});
  }
  return out;
}

double parse_value(std::string_view field, const LogColumn& c, int line, const std::string& path) {
  if (c.present != nullptr && trim(field).empty()) return c.empty_value;
  double v = 0.0;
  if (!parse_finite(field, v))
    throw InputError(path, line, c.name, "not a number: " + quote(field));
  if (c.whole && (v != std::floor(v) || v < c.min || v > c.max)) {
    throw InputError(path, line, c.name, "not a whole number in range: " + quote(field));
  }
  return v;
}

}  // namespace

bool sample_reader_knows(std::string_view column) noexcept {
  return setter_of(column) != nullptr;
}

void read_samples(const std::string& path,
                  const std::function<void(const Sample&, int line)>& each) {
  // .csv, .csv.zst, .h5 or .delta.h5, as the CSV text (docs/log-format.md)
  const std::string text = read_log_text(path);
  const auto lines = split(text, '\n');
  if (trim(lines.front()).empty()) throw InputError(path, 1, "header", "empty log");
  const auto cols = bind_columns(lines.front(), path);
  bool any = false;
  double last_t_s = 0.0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    // a '#' line marks how a failed run ended (docs/log-format.md)
    if (trim(lines[i]).empty() || lines[i].front() == '#') continue;
    const int line = static_cast<int>(i) + 1;
    const auto fields = split(lines[i], ',');
    Sample s;
    for (const Bound& b : cols) {
      const std::string_view f = b.index < fields.size() ? fields[b.index] : std::string_view();
      b.set(s, parse_value(f, *b.column, line, path));
    }
    if (any && !(s.t_s > last_t_s)) {
      throw InputError(path, line, "t", "time must increase from row to row");
    }
    any = true;
    last_t_s = s.t_s;
    each(s, line);
  }
  if (!any) throw InputError(path, 2, "row", "the log has no rows");
}

}  // namespace hb::game::app
