#pragma once
// `hapticboard run`: its options as the user typed them, and the run.

#include <set>
#include <string>

#include "game/app/run_setup.h"
#include "game/app/video_output.h"

namespace CLI {
class App;
}

namespace hb::game::app {

// the numbers stay text until do_run checks them (game/option_values.h)
struct RunOptions {
  RunChoices choices;
  std::string game;
  std::string duration;
  std::string max_time = "1800";  // a session took about half an hour (thesis L308, L1747)
  std::string seed = "1";
  std::string trials;
  std::string fps = "30";
  std::string log;
  std::string events;
  std::string summary;
  std::string player_trace;
  std::string thresholds;
  VideoChoices video;
  std::string size = "1280x720";
  bool realtime = false;
  std::string bind = "127.0.0.1";
  std::set<std::string> given;  // the options the user gave, by name
};

void add_run_options(CLI::App& run, RunOptions& o);
void add_video_options(CLI::App& app, VideoChoices& v, std::string& size, std::string& fps);

// the options the user gave, from CLI11's counts
std::set<std::string> given_options(const CLI::App& app);

// --size and --fps into `v`, the one picture output and its extension
void check_picture_choices(VideoChoices& v, const std::string& size, const std::string& fps);
bool wants_picture(const VideoChoices& v);

// plays the run; returns the exit status; throws InputError on bad input
int do_run(RunOptions& o);

}  // namespace hb::game::app
