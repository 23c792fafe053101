#include "game/log_csv.h"

#include <charconv>
#include <cstdio>

#include "game/frame_state.h"

namespace hb::game {
namespace {

struct Column {
  const char* name;
  double (*value)(const Sample&);
  // for a column that may be empty: whether it has a value at this tick
  bool (*present)(const Sample&) = nullptr;
};

// one table names and reads every column, so header and rows cannot drift
constexpr Column kColumns[] = {
    {"t", [](const Sample& s) { return s.t_s; }},
    {"hip_x", [](const Sample& s) { return s.hip_u.x(); }},
    {"hip_z", [](const Sample& s) { return s.hip_u.y(); }},
    {"nip_x", [](const Sample& s) { return s.nip_u.x(); }},
    {"nip_z", [](const Sample& s) { return s.nip_u.y(); }},
    {"cip_x", [](const Sample& s) { return s.cip_u.x(); }},
    {"cip_z", [](const Sample& s) { return s.cip_u.y(); }},
    {"ball_x", [](const Sample& s) { return s.ball_u.x(); }},
    {"ball_z", [](const Sample& s) { return s.ball_u.y(); }},
    {"ball_vx", [](const Sample& s) { return s.ball_velocity_u_per_s.x(); }},
    {"ball_vz", [](const Sample& s) { return s.ball_velocity_u_per_s.y(); }},
    {"f_hip_x", [](const Sample& s) { return s.f_hip_N.x(); }},
    {"f_hip_z", [](const Sample& s) { return s.f_hip_N.y(); }},
    {"f_cip_x", [](const Sample& s) { return s.f_cip_N.x(); }},
    {"f_cip_z", [](const Sample& s) { return s.f_cip_N.y(); }},
    {"f_ball_x", [](const Sample& s) { return s.f_ball_N.x(); }},
    {"f_ball_z", [](const Sample& s) { return s.f_ball_N.y(); }},
    {"k_hn_x", [](const Sample& s) { return s.stiffness.k_hn_N_per_u.x(); }},
    {"k_hn_z", [](const Sample& s) { return s.stiffness.k_hn_N_per_u.y(); }},
    {"k_cn_x", [](const Sample& s) { return s.stiffness.k_cn_N_per_u.x(); }},
    {"k_cn_z", [](const Sample& s) { return s.stiffness.k_cn_N_per_u.y(); }},
    {"tilt_x", [](const Sample& s) { return s.tilt_rad.x(); }},
    {"tilt_z", [](const Sample& s) { return s.tilt_rad.y(); }},
    {"path_x", [](const Sample& s) { return s.path_point_u.x(); }},
    {"path_z", [](const Sample& s) { return s.path_point_u.y(); }},
    {"trial", [](const Sample& s) { return double(s.game.trial); }},
    {"target", [](const Sample& s) { return double(s.game.target); }},
    {"collected", [](const Sample& s) { return double(s.game.collected); }},
    {"countdown", [](const Sample& s) { return double(s.game.countdown); },
     [](const Sample& s) { return s.game.countdown >= 0; }},
    {"in_pit", [](const Sample& s) { return double(s.game.in_pit); }},
    {"faults", [](const Sample& s) { return double(s.game.faults); }},
    {"done_mask", [](const Sample& s) { return double(done_mask_of(s.game)); }},
    {"role_x", [](const Sample& s) { return double(s.roles.state[0]); }},
    {"role_z", [](const Sample& s) { return double(s.roles.state[1]); }},
    {"tau_l_x", [](const Sample& s) { return s.roles.tau_low_N.x(); }},
    {"tau_l_z", [](const Sample& s) { return s.roles.tau_low_N.y(); }},
    {"tau_u_x", [](const Sample& s) { return s.roles.tau_high_N.x(); }},
    {"tau_u_z", [](const Sample& s) { return s.roles.tau_high_N.y(); }},
    {"below_x", [](const Sample& s) { return s.roles.fraction_below.x(); }},
    {"below_z", [](const Sample& s) { return s.roles.fraction_below.y(); }},
    {"above_x", [](const Sample& s) { return s.roles.fraction_above.x(); }},
    {"above_z", [](const Sample& s) { return s.roles.fraction_above.y(); }},
    {"calibrating", [](const Sample& s) { return s.roles.calibrating ? 1.0 : 0.0; }},
    {"cue_y", [](const Sample& s) { return s.roles.cue_y_N; }},
    {"f_out_x", [](const Sample& s) { return s.roles.f_out_N.x(); }},
    {"f_out_y", [](const Sample& s) { return s.roles.f_out_N.y(); }},
    {"f_out_z", [](const Sample& s) { return s.roles.f_out_N.z(); }},
    {"icon_robot", [](const Sample& s) { return s.roles.icon_robot; }},
    {"icon_human", [](const Sample& s) { return s.roles.icon_human; }},
};

}  // namespace

std::string log_header() {
  std::string h;
  for (const Column& c : kColumns) {
    if (!h.empty()) h += ',';
    h += c.name;
  }
  return h;
}

std::size_t format_log_row(const Sample& s, char* buffer, std::size_t size) noexcept {
  char* p = buffer;
  char* const end = buffer + size;
  for (const Column& c : kColumns) {
    if (p != buffer && p < end) *p++ = ',';
    if (c.present != nullptr && !c.present(s)) continue;
    const auto result = std::to_chars(p, end, c.value(s));
    if (result.ec != std::errc{}) return 0;
    p = result.ptr;
  }
  return static_cast<std::size_t>(p - buffer);
}

CsvLog::CsvLog(std::string path) : file_(std::move(path)) {
  file_.write(log_header() + "\n");
}

void CsvLog::mark_end(const char* reason, double t_s) {
  char line[128];
  std::snprintf(line, sizeof line, "# run ended: %s at t = %.3f s\n", reason, t_s);
  file_.write(line);
}

void CsvLog::write(const Sample& s) noexcept {
  const std::size_t n = format_log_row(s, row_.data(), row_.size() - 1);
  row_[n] = '\n';
  file_.write({row_.data(), n + 1});
}

}  // namespace hb::game
