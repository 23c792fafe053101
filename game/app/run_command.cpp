#include "game/app/run_command.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>

#include "game/app/batch_runner.h"
#include "game/app/device_session.h"
#include "game/app/event_log.h"
#include "game/app/exit_status.h"
#include "game/app/interrupt.h"
#include "game/app/log_format.h"
#include "game/app/log_writer.h"
#include "game/app/option_values.h"
#include "game/app/output_paths.h"
#include "game/app/player_trace.h"
#include "game/app/realtime_runner.h"
#include "game/app/recorded_run.h"
#include "game/app/render_command.h"
#include "game/app/summary.h"
#include "game/frame_state.h"
#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

// the containers ffmpeg writes H.264 into with +faststart (docs/rendering.md)
constexpr const char* kVideoExtensions[] = {".mp4", ".m4v", ".mov", ".mkv"};

std::pair<double, double> parse_thresholds(const std::string& text) {
  const std::size_t comma = text.find(',');
  double low = 0.0, high = 0.0;
  if (comma == std::string::npos || !parse_finite(std::string_view(text).substr(0, comma), low) ||
      !parse_finite(std::string_view(text).substr(comma + 1), high)) {
    throw InputError("", 0, "--thresholds", "expected LOW,HIGH in N, got " + quote(text));
  }
  return {low, high};
}

bool is_udp(const RunOptions& o) {
  return is_udp_stylus(o.choices.stylus);
}

// an option that does nothing in this run is refused, naming the conflict
void refuse_unless(bool applies, const RunOptions& o, const char* option, const char* why) {
  if (!applies && o.given.count(option) > 0) throw InputError("", 0, option, why);
}

void check_options_apply(const RunOptions& o, const RunSetup& setup) {
  refuse_unless(o.choices.stylus == "simulated", o, "--persona",
                "applies only to --stylus simulated");
  refuse_unless(setup.level.version == GameVersion::kModified, o, "--practice",
                "the original game has no practice game (modified game only)");
  refuse_unless(is_udp(o), o, "--bind", "applies only to --stylus udp:PORT");
  refuse_unless(o.choices.stylus == "simulated", o, "--player-trace",
                "applies only to --stylus simulated");
  refuse_unless(!o.realtime, o, "--player-trace",
                "is written in simulated time only (the player runs on the servo thread in real "
                "time)");
  const bool picture = wants_picture(o.video);
  refuse_unless(picture, o, "--fps", "applies only with --video or --frames");
  refuse_unless(picture, o, "--size", "applies only with --video or --frames");
  refuse_unless(picture, o, "--overlay", "applies only with --video or --frames");
  refuse_unless(!o.given.count("--duration") || o.given.count("--trials"), o, "--max-time",
                "--duration without --trials ends the run at the duration; give --trials too");
  if (is_udp(o) && !o.realtime) {
    throw InputError("", 0, "--stylus",
                     "udp:PORT needs --realtime (a device moves in wall-clock time)");
  }
}

// --duration alone: run that long; otherwise play the trials (default 1)
// and fail at --max-time
RunLimits limits_of(const RunOptions& o, const ServoParams& p) {
  const double dt = p.model.negotiation.dt_s;
  const double max_s = parse_seconds(o.max_time, "--max-time", dt, kMaxRunSeconds);
  const std::int64_t max_ticks = ticks_in(max_s, dt, "--max-time");
  if (o.given.count("--duration") > 0) {
    const double d_s = parse_seconds(o.duration, "--duration", dt, kMaxRunSeconds);
    const std::int64_t d = ticks_in(d_s, dt, "--duration");
    if (o.choices.trials == 0) return {d, false};
    return {std::min(d, max_ticks), d > max_ticks};
  }
  return {max_ticks, true};
}

struct Outputs {
  std::unique_ptr<LogWriter> log;
  std::optional<EventLog> events;
  std::optional<AtomicFile> summary;
  std::optional<VideoOutput> video;
  std::optional<PlayerTrace> trace;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

void check_video_extension(const std::string& path) {
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  for (const char* ok : kVideoExtensions) {
    if (ext == ok) return;
  }
  throw InputError(path, 0, "--video",
                   "the encoder writes .mp4, .m4v, .mov or .mkv, not " + quote(ext));
}

void check_trace_extension(const std::string& path) {
  if (path.empty()) return;
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext != ".csv") {
    throw InputError(path, 0, "--player-trace", "the trace is a .csv file, not " + quote(ext));
  }
}

void report(const RunOptions& o, const RunStats& stats, double dt_s, double wall_s) {
  std::printf(
      "ran %.3f s of simulated time (%lld ticks) in %.3f s; %zu trials; max force felt "
      "%.2f N\n",
      static_cast<double>(stats.ticks) * dt_s, static_cast<long long>(stats.ticks), wall_s,
      stats.trials.size(), stats.max_render_force_N);
  if (stats.bad_numbers > 0) {
    std::fprintf(stderr, "warning: %lld ticks had a NaN or Inf; their forces were zeroed\n",
                 static_cast<long long>(stats.bad_numbers));
  }
  for (const auto& [path, name] : {std::pair{o.log, "log"},
                                   {o.events, "events"},
                                   {o.summary, "summary"},
                                   {o.player_trace, "player trace"},
                                   {o.video.video_path, "video"},
                                   {o.video.frames_dir, "frames"}}) {
    if (!path.empty()) std::printf("%s: %s\n", name, path.c_str());
  }
}

// every path the run reads, and every path it writes
void check_paths(const RunOptions& o, const RunSetup& setup) {
  std::vector<NamedPath> inputs{{"--level", setup.level.source, PathKind::kFile}};
  for (const std::string prefix : {"scripted:", "replay:"}) {
    if (o.choices.stylus.rfind(prefix, 0) == 0) {
      inputs.push_back({"--stylus", o.choices.stylus.substr(prefix.size()), PathKind::kFile});
    }
  }
  if (!o.choices.config_path.empty()) {
    inputs.push_back({"--config", o.choices.config_path, PathKind::kFile});
  }
  std::vector<NamedPath> outputs;
  for (const auto& [option, path] : {std::pair{"--log", o.log},
                                     {"--events", o.events},
                                     {"--summary", o.summary},
                                     {"--player-trace", o.player_trace},
                                     {"--video", o.video.video_path}}) {
    if (!path.empty()) outputs.push_back({option, path, PathKind::kFile});
  }
  if (!o.video.frames_dir.empty()) {
    outputs.push_back({"--frames", o.video.frames_dir, PathKind::kFolder});
  }
  check_output_paths(inputs, outputs);
  // after the clashes: "is the same file as" says more than a wrong extension
  if (!o.log.empty()) checked_log_format(o.log, "--log");
  check_trace_extension(o.player_trace);
}

// outputs are opened last: bad input before them leaves nothing behind
void open_outputs(const RunOptions& o, const RunSetup& setup, const Device& device, Outputs& out) {
  if (wants_picture(o.video)) {
    out.video.emplace(o.video, scene_context(setup, o.video.overlay),
                      setup.params.model.negotiation.dt_s);
  }
  for (const auto& [option, path] : {std::pair{"--log", o.log},
                                     {"--events", o.events},
                                     {"--summary", o.summary},
                                     {"--player-trace", o.player_trace}}) {
    if (!path.empty()) create_parent_folders({option, path, PathKind::kFile});
  }
  const nlohmann::json record = run_record(o.choices, setup);
  if (!o.log.empty()) out.log = open_log(o.log, record);
  if (!o.events.empty()) out.events.emplace(o.events);
  if (!o.summary.empty()) out.summary.emplace(o.summary);
  if (!o.player_trace.empty()) out.trace.emplace(o.player_trace, *device.owned.player);
  if (out.events) out.events->write(record);
}

bool ended_as_asked(RunEnd end) {
  return end == RunEnd::kTrials || end == RunEnd::kDuration;
}

// what was recorded is kept even when the run failed, and marked so
void close_outputs(const RunOptions& o, const RunSetup& setup, const RunStats& stats,
                   const RealtimeStats& rt, const Device& device, Outputs& out) {
  if (out.video) out.video->finish(frame_state_of(stats.last));
  if (out.log && !ended_as_asked(stats.end))
    out.log->mark_end(to_string(stats.end), stats.last.t_s);
  if (out.log) out.log->commit();
  if (out.events) out.events->commit();
  if (out.trace) out.trace->commit();
  if (!out.summary) return;
  nlohmann::json summary = summary_json(o.choices, setup, stats);
  if (o.realtime) summary["realtime"] = realtime_json(rt, device);
  write_summary(*out.summary, summary);
}

int exit_status(const RunOptions& o, const RunStats& stats, const RealtimeStats& rt) {
  if (stats.end == RunEnd::kInterrupted) {
    std::fprintf(stderr, "hapticboard: interrupted at t = %.3f s; outputs kept\n", stats.last.t_s);
    return kExitInterrupted;
  }
  if (stats.end == RunEnd::kFailure) {
    std::fprintf(
        stderr, "hapticboard: stopped at t = %.3f s: %s; force set to zero, outputs kept\n",
        stats.last.t_s, rt.reason.empty() ? "a NaN or Inf in the force" : rt.reason.c_str());
    return kExitRuntime;
  }
  if (stats.end == RunEnd::kMaxTime) {
    std::fprintf(stderr, "hapticboard: max time of %s s reached with %zu of %d trials done\n",
                 o.max_time.c_str(), stats.trials.size(), o.choices.trials);
    return kExitRuntime;
  }
  return kExitOk;
}

// the numbers and names of the options, before the setup reads any file
void parse_choices(RunOptions& o) {
  if (!o.game.empty()) o.choices.game = parse_game(o.game);
  if (!o.thresholds.empty()) o.choices.thresholds = parse_thresholds(o.thresholds);
  o.choices.seed = parse_seed(o.seed, "--seed");
  if (o.given.count("--trials") > 0) {
    o.choices.trials = static_cast<int>(parse_whole(o.trials, "--trials", 1, kMaxTrials));
  } else if (o.given.count("--duration") == 0) {
    o.choices.trials = 1;
  }
}

}  // namespace

void add_video_options(CLI::App& app, VideoChoices& v, std::string& size, std::string& fps) {
  app.add_option("--frames", v.frames_dir, "write a PNG sequence into this folder (default none)")
      ->type_name("DIR");
  app.add_option("--video", v.video_path,
                 "write an H.264 video: .mp4, .m4v, .mov or .mkv (needs ffmpeg; default none)")
      ->type_name("PATH");
  app.add_option("--fps", fps, "frames per second of the picture, 1..1000 (default 30)")
      ->type_name("N");
  app.add_option("--size", size, "WxH in pixels, 16..7680 x 16..4320, even (default 1280x720)")
      ->type_name("WxH");
  app.add_flag("--overlay", v.overlay,
               "draw HIP, NIP, CIP, springs, path and forces (default off)");
}

void add_run_options(CLI::App& run, RunOptions& o) {
  run.add_option("--stylus", o.choices.stylus,
                 "what moves the HIP: scripted:PATH (a CSV script), simulated (a player), "
                 "replay:LOG (a recorded run's HIP, docs/stylus-scripts.md) or udp:PORT (a "
                 "device, with --realtime; docs/device-protocol.md)")
      ->required()
      ->type_name("KIND");
  run.add_option("--persona", o.choices.persona,
                 "the simulated player: novice (default), expert, dominant, submissive, unaware "
                 "(regions of the population of docs/simulated-player.md) or population")
      ->type_name("NAME");
  run.add_option("--game", o.game,
                 "original or modified: picks the default level (default modified)")
      ->type_name("NAME");
  run.add_option("--level", o.choices.level_path,
                 "a level file (docs/levels.md; default the game's level in assets/levels/)")
      ->type_name("PATH");
  run.add_option("--trials", o.trials,
                 "end after this many trials, 1..10000 (default 1, or none with --duration)")
      ->type_name("N");
  run.add_option("--duration", o.duration,
                 "end after this many simulated seconds, 0.001..1e6 (default: play the trials)")
      ->type_name("S");
  run.add_option("--max-time", o.max_time,
                 "simulated seconds, 0.001..1e6, after which unfinished trials fail the run "
                 "(default 1800)")
      ->type_name("S");
  run.add_option("--seed", o.seed, "seed of every random choice, 0..2^64-1 (default 1)")
      ->type_name("N");
  run.add_option("--condition", o.choices.condition,
                 "guidance: NG, EC (default), RE or VHC (docs/conditions.md)")
      ->type_name("NAME");
  run.add_option("--thresholds", o.thresholds,
                 "LOW,HIGH: fix the role-exchange force thresholds (N), RE and VHC only "
                 "(default: calibrated)")
      ->type_name("LOW,HIGH");
  run.add_flag("--practice", o.choices.practice,
               "modified game: play one no-guidance practice game first (default off)");
  run.add_option("--config", o.choices.config_path,
                 "JSON file overriding model parameters (docs/config.md; default none)")
      ->type_name("PATH");
  run.add_option("--log", o.log,
                 "write the 1 kHz log to this file: .csv, .csv.zst (zstd), .h5 (HDF5) or "
                 ".delta.h5 (HDF5, smaller; other readers need its plugin; "
                 "docs/log-format.md; default none)")
      ->type_name("PATH");
  run.add_option("--events", o.events, "write the events to this JSON Lines file (default none)")
      ->type_name("PATH");
  run.add_option("--summary", o.summary, "write the run's summary to this JSON file (default none)")
      ->type_name("PATH");
  run.add_option("--player-trace", o.player_trace,
                 "--stylus simulated: write the player's zone, stance and what they rest on, a "
                 "row a tick, to this .csv file (docs/simulated-player.md; default none)")
      ->type_name("PATH");
  add_video_options(run, o.video, o.size, o.fps);
  run.add_flag("--realtime", o.realtime,
               "run the servo at 1 kHz of wall-clock time (docs/realtime.md; default off)");
  run.add_option("--bind", o.bind, "the address a udp:PORT device listens on (default 127.0.0.1)")
      ->type_name("ADDRESS");
}

std::set<std::string> given_options(const CLI::App& app) {
  std::set<std::string> given;
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0) continue;
    given.insert(opt->get_name());
    // an empty value would read as "not given"
    for (const std::string& value : opt->results()) {
      if (value.empty() && opt->get_expected_min() > 0) {
        throw InputError("", 0, opt->get_name(), "needs a value, got ''");
      }
    }
  }
  return given;
}

bool wants_picture(const VideoChoices& v) {
  return !v.frames_dir.empty() || !v.video_path.empty();
}

void check_picture_choices(VideoChoices& v, const std::string& size, const std::string& fps) {
  parse_size(size, v);
  v.fps = static_cast<int>(parse_whole(fps, "--fps", 1, 1000));
  if (!v.frames_dir.empty() && !v.video_path.empty()) {
    throw InputError("", 0, "--video", "give --video or --frames, not both");
  }
  if (v.video_path.empty()) return;
  check_video_extension(v.video_path);
  // H.264 in yuv420p halves the colour resolution in both directions
  if (v.width_px % 2 != 0 || v.height_px % 2 != 0) {
    throw InputError("", 0, "--size", "a video needs an even width and height, got " + quote(size));
  }
}

int do_run(RunOptions& o) {
  catch_interrupts();
  parse_choices(o);
  RunSetup setup = make_run_setup(o.choices);
  check_options_apply(o, setup);
  const RunLimits limits = limits_of(o, setup.params);
  check_picture_choices(o.video, o.size, o.fps);
  check_paths(o, setup);
  RealtimeStats rt;
  // before the device's I/O thread, the renderer, ffmpeg and the writer exist
  if (o.realtime) rt.other_cpus = keep_off_servo_core();
  Device device = make_device(o.choices, o.bind, setup.params);
  apply_device_safety(setup.params, device, o.realtime);
  Outputs out;
  open_outputs(o, setup, device, out);
  ServoState state(setup.params);
  const auto start = std::chrono::steady_clock::now();
  RunOutputs outputs{out.log.get(), out.events ? &*out.events : nullptr,
                     out.video ? &*out.video : nullptr};
  outputs.trace = out.trace ? &*out.trace : nullptr;
  const RunStats stats = play_on_device(setup, state, device, o.realtime, limits, outputs, rt);
  close_outputs(o, setup, stats, rt, device, out);
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  report(o, stats, setup.params.model.negotiation.dt_s, wall.count());
  if (o.realtime) std::printf("%s", haptics::format_report(rt.timing).c_str());
  return exit_status(o, stats, rt);
}

}  // namespace hb::game::app
