#include "game/app/cli.h"

#include <cstdio>

#include <CLI/CLI.hpp>

#include "game/app/experiment_command.h"
#include "game/app/experiment_merge.h"
#include "game/app/measure_command.h"
#include "game/app/questionnaire_command.h"
#include "game/app/render_command.h"
#include "game/app/report_command.h"
#include "game/app/run_command.h"
#include "game/app/scenario.h"
#include "game/input_error.h"

namespace hb::game::app {
namespace {

// risk: CLI11 echoes a whole argument in its messages; a longer cut floods
// the terminal, a shorter one hides the option's name
constexpr std::size_t kMaxParseMessageChars = 200;

int bad_usage(const CLI::ParseError& e) {
  std::string text = e.what();
  if (text.size() > kMaxParseMessageChars) text = text.substr(0, kMaxParseMessageChars) + "...";
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  std::fprintf(stderr, "hapticboard: %s\n", text.c_str());
  return kExitBadInput;
}

struct RenderOptions {
  RenderChoices choices;
  std::string size = "1280x720";
  std::string fps = "30";
  std::string game;
};

CLI::App* add_render(CLI::App& app, RenderOptions& r) {
  CLI::App* render =
      app.add_subcommand("render", "draw a recorded run (its log) into a video or frames");
  render->add_option("log", r.choices.log_path, "the run's --log CSV")->required();
  render->add_option("--events", r.choices.events_path,
                     "the run's --events file: level, seed, condition and the messages");
  render->add_option("--level", r.choices.run.level_path,
                     "the level played (default: from --events)");
  render->add_option("--game", r.game, "original or modified (default: from --events)");
  render->add_option("--condition", r.choices.run.condition,
                     "the condition played: icons under VHC (default: from --events, else EC)");
  add_video_options(*render, r.choices.video, r.size, r.fps);
  return render;
}

int do_render(RenderOptions& r, const CLI::App& render) {
  given_options(render);  // refuses empty values
  RenderChoices& c = r.choices;
  c.level_given = !c.run.level_path.empty();
  c.condition_given = render.count("--condition") > 0;
  c.game_given = !r.game.empty();
  if (c.game_given) c.run.game = parse_game(r.game);
  check_picture_choices(c.video, r.size, r.fps);
  if (!wants_picture(c.video)) {
    throw InputError("", 0, "--video", "give --video PATH.mp4 or --frames DIR");
  }
  c.run.stylus = "simulated";
  return render_recorded_run(c);
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"hapticboard: haptic shared control on a tilting board"};
  app.require_subcommand(1);
  RunOptions run_options;
  CLI::App* run = app.add_subcommand("run", "play a run in simulated time (or --realtime)");
  add_run_options(*run, run_options);
  RenderOptions render_options;
  CLI::App* render = add_render(app, render_options);
  ExperimentOptions experiment_options;
  CLI::App* experiment = app.add_subcommand(
      "experiment", "a study of the thesis's protocols, with simulated participants or people");
  add_experiment_options(*experiment, experiment_options);
  MergeOptions merge_options;
  CLI::App* merge = app.add_subcommand("merge", "join the shards of an experiment");
  add_merge_options(*merge, merge_options);
  MeasureChoices measure_options;
  CLI::App* measure = add_measure_command(app, measure_options);
  ReportOptions report_options;
  CLI::App* report = add_report_command(app, report_options);
  QuestionnaireOptions questionnaire_options;
  CLI::App* questionnaire = add_questionnaire_command(app, questionnaire_options);
  std::vector<std::string> scenarios;
  CLI::App* scenario = app.add_subcommand("scenario", "play scenario files and check them");
  scenario->add_option("files", scenarios, "scenario files (docs/scenarios.md)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return bad_usage(e);
  }
  try {
    if (run->parsed()) {
      run_options.given = given_options(*run);
      return do_run(run_options);
    }
    if (scenario->parsed()) return run_scenarios(scenarios);
    if (render->parsed()) return do_render(render_options, *render);
    if (measure->parsed()) return measure_recorded_run(measure_options);
    if (merge->parsed()) return do_merge(merge_options);
    if (report->parsed()) return run_report(report_options);
    if (questionnaire->parsed()) return print_questionnaire(questionnaire_options);
    if (experiment->parsed()) {
      experiment_options.given = given_options(*experiment);  // refuses empty values
      return do_experiment(experiment_options);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "hapticboard: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hapticboard: error: %s\n", e.what());
    return kExitRuntime;
  }
  return kExitOk;
}

}  // namespace hb::game::app
