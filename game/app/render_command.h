#pragma once
// `hapticboard render LOG.csv [--events E.jsonl] --video V.mp4 | --frames DIR`:
// a recorded run drawn after the fact, frame for frame as it was drawn live.

#include <string>

#include "game/app/run_setup.h"
#include "game/app/video_output.h"

namespace hb::game::app {

struct RenderChoices {
  std::string log_path;
  std::string events_path;
  // the level and condition; the events' "run" record fills what is not given
  RunChoices run;
  bool level_given = false;
  bool condition_given = false;
  bool game_given = false;
  VideoChoices video;
};

// throws InputError; returns the exit status
int render_recorded_run(RenderChoices choices);

// the scene context of a run: its level, icons under VHC, the overlay
SceneContext scene_context(const RunSetup& setup, bool overlay);

}  // namespace hb::game::app
