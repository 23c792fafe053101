#include "game/frame_state.h"

#include <array>
#include <cmath>
#include <unordered_map>

#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game {

std::uint32_t done_mask_of(const GameSample& g) noexcept {
  std::uint32_t mask = 0;
  for (std::size_t i = 0; i < g.targets.size(); ++i) {
    if (g.targets[i] == TargetState::kDone) mask |= 1u << i;
  }
  return mask;
}

FrameState frame_state_of(const Sample& s) noexcept {
  FrameState f;
  f.t_s = s.t_s;
  f.ball_u = s.ball_u;
  f.tilt_rad = s.tilt_rad;
  f.hip_u = s.hip_u;
  f.nip_u = s.nip_u;
  f.cip_u = s.cip_u;
  f.path_point_u = s.path_point_u;
  f.f_hip_N = s.f_hip_N;
  f.f_cip_N = s.f_cip_N;
  f.trial = s.game.trial;
  f.target = s.game.target;
  f.done_mask = done_mask_of(s.game);
  f.countdown = s.game.countdown;
  f.in_pit = s.game.in_pit;
  f.role_x = s.roles.state[0];
  f.role_z = s.roles.state[1];
  f.icon_robot = s.roles.icon_robot;
  f.icon_human = s.roles.icon_human;
  return f;
}

namespace {

// the columns a frame needs, in the order of kFrameColumns
constexpr std::array<const char*, 26> kFrameColumns = {
    "t",       "ball_x",  "ball_z",  "tilt_x",     "tilt_z",    "hip_x",     "hip_z",
    "nip_x",   "nip_z",   "cip_x",   "cip_z",      "path_x",    "path_z",    "f_hip_x",
    "f_hip_z", "f_cip_x", "f_cip_z", "trial",      "target",    "done_mask", "countdown",
    "in_pit",  "role_x",  "role_z",  "icon_robot", "icon_human"};

std::array<std::size_t, kFrameColumns.size()> column_indices(std::string_view header,
                                                             const std::string& path) {
  std::unordered_map<std::string, std::size_t> at;
  const auto names = split(header, ',');
  for (std::size_t i = 0; i < names.size(); ++i) at[std::string(trim(names[i]))] = i;
  std::array<std::size_t, kFrameColumns.size()> idx{};
  for (std::size_t c = 0; c < kFrameColumns.size(); ++c) {
    const auto it = at.find(kFrameColumns[c]);
    if (it == at.end()) throw InputError(path, 1, kFrameColumns[c], "column missing from the log");
    idx[c] = it->second;
  }
  return idx;
}

// the whole-number columns and their ranges: a value outside would not
// fit the frame's integer (and is no log this program wrote)
struct WholeRange {
  std::size_t column;
  double min, max;
};
constexpr WholeRange kWholeColumns[] = {{17, 0, 1e6},  {18, -1, 31},  {19, 0, 4294967295.0},
                                        {20, -1, 1e6}, {21, -1, 1e6}, {22, 0, 4},
                                        {23, 0, 4}};

double parse_field(std::string_view field, std::size_t c, int line, const std::string& path) {
  double v = 0.0;
  if (std::string_view(kFrameColumns[c]) == "countdown" && trim(field).empty()) return -1.0;
  if (!parse_finite(field, v)) {
    throw InputError(path, line, kFrameColumns[c], "not a number: " + quote(field));
  }
  for (const WholeRange& w : kWholeColumns) {
    if (w.column == c && (v != std::floor(v) || v < w.min || v > w.max)) {
      throw InputError(path, line, kFrameColumns[c],
                       "not a whole number in range: " + quote(field));
    }
  }
  return v;
}

FrameState parse_row(const std::vector<std::string_view>& f,
                     const std::array<std::size_t, kFrameColumns.size()>& idx, int line,
                     const std::string& path) {
  double v[kFrameColumns.size()];
  for (std::size_t c = 0; c < kFrameColumns.size(); ++c) {
    const std::string_view field = idx[c] < f.size() ? f[idx[c]] : std::string_view();
    v[c] = parse_field(field, c, line, path);
  }
  FrameState s;
  s.t_s = v[0];
  s.ball_u = {v[1], v[2]};
  s.tilt_rad = {v[3], v[4]};
  s.hip_u = {v[5], v[6]};
  s.nip_u = {v[7], v[8]};
  s.cip_u = {v[9], v[10]};
  s.path_point_u = {v[11], v[12]};
  s.f_hip_N = {v[13], v[14]};
  s.f_cip_N = {v[15], v[16]};
  s.trial = static_cast<int>(v[17]);
  s.target = static_cast<int>(v[18]);
  s.done_mask = static_cast<std::uint32_t>(v[19]);
  s.countdown = static_cast<int>(v[20]);
  s.in_pit = static_cast<int>(v[21]);
  s.role_x = static_cast<int>(v[22]);
  s.role_z = static_cast<int>(v[23]);
  s.icon_robot = v[24];
  s.icon_human = v[25];
  return s;
}

}  // namespace

std::vector<FrameState> read_frame_states(const std::string& path) {
  const std::string text = read_text_file(path);
  const auto lines = split(text, '\n');
  if (trim(lines.front()).empty()) throw InputError(path, 1, "header", "empty log");
  const auto idx = column_indices(lines.front(), path);
  std::vector<FrameState> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    // a '#' line marks how a failed run ended (docs/log-format.md)
    if (trim(lines[i]).empty() || lines[i].front() == '#') continue;
    const int line = static_cast<int>(i) + 1;
    out.push_back(parse_row(split(lines[i], ','), idx, line, path));
    if (out.size() > 1 && !(out.back().t_s > out[out.size() - 2].t_s)) {
      throw InputError(path, line, "t", "time must increase from row to row");
    }
  }
  if (out.empty()) throw InputError(path, 2, "row", "the log has no rows");
  return out;
}

}  // namespace hb::game
