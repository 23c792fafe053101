#include "game/app/render_command.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "game/app/interrupt.h"
#include "game/app/log_reader.h"
#include "game/app/output_paths.h"
#include "game/app/recorded_run.h"
#include "game/frame_state.h"
#include "game/input_error.h"
#include "render/progress_bar.h"

namespace hb::game::app {
namespace {

// risk: the first row is one tick after the start; a ball that moved
// further has not started at this level's start
constexpr double kStartTolerance_ball_radii = 1.0;

// a choice given on the command line must agree with the recorded one
void check_agrees(bool given, const std::string& chosen, const std::string& recorded,
                  const RecordedRun& r, const char* option, const char* field) {
  if (!given || chosen == recorded) return;
  throw InputError(r.path, 1, field,
                   std::string("the run played ") + quote(recorded) + ", but " + option + " says " +
                       quote(chosen));
}

// the events' run record fills what the command line did not give
void apply_recorded(const RecordedRun& r, RenderChoices& c) {
  const std::string game = c.run.game ? std::string(to_string(*c.run.game)) : std::string();
  check_agrees(c.game_given, game, r.game, r, "--game", "game");
  check_agrees(c.condition_given, c.run.condition, r.condition, r, "--condition", "condition");
  if (!c.level_given) c.run.level_path = r.level_file;
  if (!r.level_hash.empty() && file_hash(c.run.level_path) != r.level_hash) {
    throw InputError(r.path, 1, c.level_given ? "level_hash" : "level_file",
                     quote(c.run.level_path) + " is not the level file the run played" +
                         (c.level_given ? " (--level)" : " (it changed since)"));
  }
  if (!r.config_file.empty()) {
    c.run.config_path = r.config_file;
    if (file_hash(r.config_file) != r.config_hash) {
      throw InputError(r.path, 1, "config_file",
                       quote(r.config_file) + " changed since the run played it");
    }
  }
  if (!c.condition_given) c.run.condition = r.condition;
  c.run.game = parse_game(r.game);
  if (load_level(c.run.level_path, r.seed).version != *c.run.game) {
    throw InputError(r.path, 1, "game",
                     "the run played the " + r.game + " game, but " + quote(c.run.level_path) +
                         " is a level of the other");
  }
  c.run.seed = r.seed;
  c.run.first_order = r.first_order;
}

// the log must be of this level: its ball starts at the level's start and
// its targets are the level's
void check_log_fits_level(const std::vector<FrameState>& states, const RunSetup& setup,
                          const std::string& log_path) {
  const Level& level = setup.level;
  const double tolerance_u = kStartTolerance_ball_radii * setup.params.model.board.ball_radius_u;
  if ((states.front().ball_u - setup.params.model.board.ball_start_u).norm() > tolerance_u) {
    throw InputError(log_path, 2, "ball_x",
                     "the ball does not start at the start of level " + quote(level.source) +
                         ": the log is of another level or game");
  }
  const auto targets = static_cast<int>(level.cylinders.size());
  const Eigen::Vector2d half(level.width_u / 2 + tolerance_u, level.depth_u / 2 + tolerance_u);
  for (const FrameState& s : states) {
    const std::string at = " (row at t = " + std::to_string(s.t_s) + " s)";
    if ((s.ball_u.cwiseAbs() - half).maxCoeff() > 0.0) {
      throw InputError(log_path, 0, "ball_x",
                       "the ball leaves the board of level " + quote(level.source) + at);
    }
    const bool mask_fits = targets >= 32 || (s.done_mask >> targets) == 0;
    if (s.target < targets && mask_fits) continue;
    throw InputError(log_path, 0, s.target >= targets ? "target" : "done_mask",
                     "names a target level " + quote(level.source) + " does not have" + at);
  }
}

// the events and the log are of one run: the same trials and times
void check_log_fits_events(const std::vector<FrameState>& states, const RecordedRun& r,
                           double dt_s) {
  const int last_trial = states.back().trial;
  if (!r.trial_starts.empty() && last_trial != r.trial_starts.back()) {
    throw InputError(r.path, 0, "trial",
                     "the events start " + std::to_string(r.trial_starts.size()) +
                         " trials but the log ends in trial " + std::to_string(last_trial));
  }
  if (r.last_t_s > states.back().t_s + dt_s) {
    throw InputError(r.path, 0, "t",
                     "the events go on after the log ends (t = " + std::to_string(r.last_t_s) +
                         " s, the log's last row " + std::to_string(states.back().t_s) + " s)");
  }
}

void check_render_paths(const RenderChoices& c, const RunSetup& setup) {
  std::vector<NamedPath> inputs{{"log", c.log_path, PathKind::kFile},
                                {"--level", setup.level.source, PathKind::kFile}};
  if (!c.events_path.empty()) inputs.push_back({"--events", c.events_path, PathKind::kFile});
  if (!c.run.config_path.empty()) {
    inputs.push_back({"config", c.run.config_path, PathKind::kFile});
  }
  std::vector<NamedPath> outputs;
  if (!c.video.video_path.empty())
    outputs.push_back({"--video", c.video.video_path, PathKind::kFile});
  if (!c.video.frames_dir.empty()) {
    outputs.push_back({"--frames", c.video.frames_dir, PathKind::kFolder});
  }
  check_output_paths(inputs, outputs);
}

// draws every tick's state; returns how many ticks it drew (fewer when a
// signal stopped it)
std::size_t draw(const std::vector<FrameState>& states, const RecordedRun& recorded,
                 VideoOutput& video) {
  render::ProgressBar bar(static_cast<std::int64_t>(states.size()), "render");
  std::size_t next_message = 0;
  for (std::size_t tick = 0; tick < states.size(); ++tick) {
    if (interrupted()) return tick;
    const double t = states[tick].t_s;
    while (next_message < recorded.messages.size() && recorded.messages[next_message].first <= t) {
      video.on_message(recorded.messages[next_message].first,
                       recorded.messages[next_message].second);
      ++next_message;
    }
    video.on_tick(static_cast<std::int64_t>(tick), states[tick]);
    if (tick % 1000 == 0) bar.update(static_cast<std::int64_t>(tick));
  }
  bar.finish();
  return states.size();
}

}  // namespace

SceneContext scene_context(const RunSetup& setup, bool overlay) {
  SceneContext c;
  c.level = setup.level;
  // the same rule as the player's view (game/view_builder.cpp)
  c.show_role_icons = condition_has_cues(setup.params.condition.condition);
  c.overlay = overlay;
  c.picture = setup.params.model.picture;
  return c;
}

int render_recorded_run(RenderChoices c) {
  catch_interrupts();
  RecordedRun recorded;
  if (!c.events_path.empty()) {
    recorded = read_recorded_events(c.events_path);
    apply_recorded(recorded, c);
  }
  const RunSetup setup = make_run_setup(c.run);
  check_render_paths(c, setup);
  const std::vector<FrameState> states = read_frame_states(c.log_path);
  const double dt = setup.params.model.negotiation.dt_s;
  check_log_fits_level(states, setup, c.log_path);
  if (!c.events_path.empty()) check_log_fits_events(states, recorded, dt);
  VideoOutput video(c.video, scene_context(setup, c.video.overlay), dt);
  const std::size_t drawn = draw(states, recorded, video);
  const bool whole = drawn == states.size();
  video.finish(states[drawn == 0 ? 0 : drawn - 1]);
  const std::string out = c.video.video_path.empty() ? c.video.frames_dir : c.video.video_path;
  if (!whole) {
    std::fprintf(stderr, "hapticboard: interrupted; %lld frames kept in %s\n",
                 static_cast<long long>(video.frames()), out.c_str());
    return kExitInterrupted;
  }
  std::printf("rendered %lld frames at %d fps: %s\n", static_cast<long long>(video.frames()),
              c.video.fps, out.c_str());
  return 0;
}

}  // namespace hb::game::app
