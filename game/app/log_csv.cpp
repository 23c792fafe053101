#include "game/app/log_csv.h"

#include <charconv>
#include <cstdio>

#include "game/app/log_format.h"
#include "game/frame_state.h"

namespace hb::game::app {
namespace {

using S = const Sample&;
using F = FrameState&;

// the frame's integer columns and their ranges (read_frame_states)
constexpr double kMaxCount = 1e6;
constexpr double kMaxMask = 4294967295.0;
// a target index the 32 bits of done_mask can mark
constexpr double kMaxTargetIndex = 31;

// one table names, writes and reads every column, so header, rows and the
// reader cannot drift
constexpr LogColumn kColumns[] = {
    {.name = "t",
     .unit = "s",
     .value = [](S s) { return s.t_s; },
     .to_frame = [](F f, double v) { f.t_s = v; }},
    {.name = "hip_x",
     .unit = "u",
     .value = [](S s) { return s.hip_u.x(); },
     .to_frame = [](F f, double v) { f.hip_u.x() = v; }},
    {.name = "hip_z",
     .unit = "u",
     .value = [](S s) { return s.hip_u.y(); },
     .to_frame = [](F f, double v) { f.hip_u.y() = v; }},
    {.name = "nip_x",
     .unit = "u",
     .value = [](S s) { return s.nip_u.x(); },
     .to_frame = [](F f, double v) { f.nip_u.x() = v; }},
    {.name = "nip_z",
     .unit = "u",
     .value = [](S s) { return s.nip_u.y(); },
     .to_frame = [](F f, double v) { f.nip_u.y() = v; }},
    {.name = "cip_x",
     .unit = "u",
     .value = [](S s) { return s.cip_u.x(); },
     .to_frame = [](F f, double v) { f.cip_u.x() = v; }},
    {.name = "cip_z",
     .unit = "u",
     .value = [](S s) { return s.cip_u.y(); },
     .to_frame = [](F f, double v) { f.cip_u.y() = v; }},
    {.name = "ball_x",
     .unit = "u",
     .value = [](S s) { return s.ball_u.x(); },
     .to_frame = [](F f, double v) { f.ball_u.x() = v; }},
    {.name = "ball_z",
     .unit = "u",
     .value = [](S s) { return s.ball_u.y(); },
     .to_frame = [](F f, double v) { f.ball_u.y() = v; }},
    {.name = "ball_vx", .unit = "u/s", .value = [](S s) { return s.ball_velocity_u_per_s.x(); }},
    {.name = "ball_vz", .unit = "u/s", .value = [](S s) { return s.ball_velocity_u_per_s.y(); }},
    {.name = "f_hip_x",
     .unit = "N",
     .value = [](S s) { return s.f_hip_N.x(); },
     .to_frame = [](F f, double v) { f.f_hip_N.x() = v; }},
    {.name = "f_hip_z",
     .unit = "N",
     .value = [](S s) { return s.f_hip_N.y(); },
     .to_frame = [](F f, double v) { f.f_hip_N.y() = v; }},
    {.name = "f_cip_x",
     .unit = "N",
     .value = [](S s) { return s.f_cip_N.x(); },
     .to_frame = [](F f, double v) { f.f_cip_N.x() = v; }},
    {.name = "f_cip_z",
     .unit = "N",
     .value = [](S s) { return s.f_cip_N.y(); },
     .to_frame = [](F f, double v) { f.f_cip_N.y() = v; }},
    {.name = "f_ball_x", .unit = "N", .value = [](S s) { return s.f_ball_N.x(); }},
    {.name = "f_ball_z", .unit = "N", .value = [](S s) { return s.f_ball_N.y(); }},
    {.name = "k_hn_x", .unit = "N/u", .value = [](S s) { return s.stiffness.k_hn_N_per_u.x(); }},
    {.name = "k_hn_z", .unit = "N/u", .value = [](S s) { return s.stiffness.k_hn_N_per_u.y(); }},
    {.name = "k_cn_x", .unit = "N/u", .value = [](S s) { return s.stiffness.k_cn_N_per_u.x(); }},
    {.name = "k_cn_z", .unit = "N/u", .value = [](S s) { return s.stiffness.k_cn_N_per_u.y(); }},
    {.name = "tilt_x",
     .unit = "rad",
     .value = [](S s) { return s.tilt_rad.x(); },
     .to_frame = [](F f, double v) { f.tilt_rad.x() = v; }},
    {.name = "tilt_z",
     .unit = "rad",
     .value = [](S s) { return s.tilt_rad.y(); },
     .to_frame = [](F f, double v) { f.tilt_rad.y() = v; }},
    {.name = "path_x",
     .unit = "u",
     .value = [](S s) { return s.path_point_u.x(); },
     .to_frame = [](F f, double v) { f.path_point_u.x() = v; }},
    {.name = "path_z",
     .unit = "u",
     .value = [](S s) { return s.path_point_u.y(); },
     .to_frame = [](F f, double v) { f.path_point_u.y() = v; }},
    {.name = "trial",
     .unit = "",
     .value = [](S s) { return double(s.game.trial); },
     .to_frame = [](F f, double v) { f.trial = static_cast<int>(v); },
     .whole = true,
     .min = 0,
     .max = kMaxCount},
    {.name = "target",
     .unit = "",
     .value = [](S s) { return double(s.game.target); },
     .to_frame = [](F f, double v) { f.target = static_cast<int>(v); },
     .whole = true,
     .min = -1,
     .max = kMaxTargetIndex},
    {.name = "collected", .unit = "", .value = [](S s) { return double(s.game.collected); }},
    {.name = "countdown",
     .unit = "counts",
     .value = [](S s) { return double(s.game.countdown); },
     .present = [](S s) { return s.game.countdown >= 0; },
     .empty_value = -1.0,
     .to_frame = [](F f, double v) { f.countdown = static_cast<int>(v); },
     .whole = true,
     .min = -1,
     .max = kMaxCount},
    {.name = "in_pit",
     .unit = "",
     .value = [](S s) { return double(s.game.in_pit); },
     .to_frame = [](F f, double v) { f.in_pit = static_cast<int>(v); },
     .whole = true,
     .min = -1,
     .max = kMaxCount},
    {.name = "faults", .unit = "", .value = [](S s) { return double(s.game.faults); }},
    {.name = "done_mask",
     .unit = "bit mask",
     .value = [](S s) { return double(done_mask_of(s.game)); },
     .to_frame = [](F f, double v) { f.done_mask = static_cast<std::uint32_t>(v); },
     .whole = true,
     .min = 0,
     .max = kMaxMask},
    {.name = "role_x",
     .unit = "state",
     .value = [](S s) { return double(s.roles.state[0]); },
     .to_frame = [](F f, double v) { f.role_x = static_cast<int>(v); },
     .whole = true,
     .min = 0,
     .max = 4},
    {.name = "role_z",
     .unit = "state",
     .value = [](S s) { return double(s.roles.state[1]); },
     .to_frame = [](F f, double v) { f.role_z = static_cast<int>(v); },
     .whole = true,
     .min = 0,
     .max = 4},
    {.name = "tau_l_x", .unit = "N", .value = [](S s) { return s.roles.tau_low_N.x(); }},
    {.name = "tau_l_z", .unit = "N", .value = [](S s) { return s.roles.tau_low_N.y(); }},
    {.name = "tau_u_x", .unit = "N", .value = [](S s) { return s.roles.tau_high_N.x(); }},
    {.name = "tau_u_z", .unit = "N", .value = [](S s) { return s.roles.tau_high_N.y(); }},
    {.name = "below_x", .unit = "0 .. 1", .value = [](S s) { return s.roles.fraction_below.x(); }},
    {.name = "below_z", .unit = "0 .. 1", .value = [](S s) { return s.roles.fraction_below.y(); }},
    {.name = "above_x", .unit = "0 .. 1", .value = [](S s) { return s.roles.fraction_above.x(); }},
    {.name = "above_z", .unit = "0 .. 1", .value = [](S s) { return s.roles.fraction_above.y(); }},
    {.name = "calibrating",
     .unit = "0 or 1",
     .value = [](S s) { return s.roles.calibrating ? 1.0 : 0.0; }},
    {.name = "cue_y", .unit = "N", .value = [](S s) { return s.roles.cue_y_N; }},
    {.name = "f_out_x", .unit = "N", .value = [](S s) { return s.roles.f_out_N.x(); }},
    {.name = "f_out_y", .unit = "N", .value = [](S s) { return s.roles.f_out_N.y(); }},
    {.name = "f_out_z", .unit = "N", .value = [](S s) { return s.roles.f_out_N.z(); }},
    {.name = "icon_robot",
     .unit = "0 .. 1",
     .value = [](S s) { return s.roles.icon_robot; },
     .to_frame = [](F f, double v) { f.icon_robot = v; }},
    {.name = "icon_human",
     .unit = "0 .. 1",
     .value = [](S s) { return s.roles.icon_human; },
     .to_frame = [](F f, double v) { f.icon_human = v; }},
};

}  // namespace

std::span<const LogColumn> log_columns() noexcept {
  return kColumns;
}

std::string log_header() {
  std::string h;
  for (const LogColumn& c : kColumns) {
    if (!h.empty()) h += ',';
    h += c.name;
  }
  return h;
}

std::size_t format_log_row(const Sample& s, char* buffer, std::size_t size) noexcept {
  char* p = buffer;
  char* const end = buffer + size;
  for (const LogColumn& c : kColumns) {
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
  file_.write(end_mark_line(reason, t_s));
}

void CsvLog::write(const Sample& s) noexcept {
  const std::size_t n = format_log_row(s, row_.data(), row_.size() - 1);
  row_[n] = '\n';
  file_.write({row_.data(), n + 1});
}

}  // namespace hb::game::app
