#pragma once
// Everything a run is made of, from the user's choices: the level, the
// defaults of its version, the config's overrides, the rules and the stylus.
// Shared by `hapticboard run` and the scenario runner.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "game/app/device_io.h"
#include "game/condition.h"
#include "game/level.h"
#include "game/player/personas.h"
#include "game/servo.h"

namespace hb::game::player {
class SimulatedPlayer;
}  // namespace hb::game::player

namespace hb::game::app {

struct RunChoices {
  std::optional<GameVersion> game;  // --game; else the level's
  std::string level_path;           // --level; else the game's default level
  std::string config_path;          // --config
  std::string stylus;               // --stylus scripted:PATH, replay:LOG or simulated
  std::uint64_t seed = 1;
  int trials = 0;                                       // 0: no trial limit
  std::string condition = "EC";                         // --condition NG|EC|RE|VHC
  std::optional<std::pair<double, double>> thresholds;  // --thresholds LOW,HIGH
  bool practice = false;                                // --practice
  std::string persona = "novice";                       // --persona, for --stylus simulated
  // the level's target orders start at this trial index (an experiment's
  // later blocks of a condition; docs/experiments.md)
  int first_order = 0;
};

struct RunSetup {
  Level level;
  ServoParams params;
};

// more overrides after the config file (a scenario's "config"); it may throw
// InputError naming its own file
using ConfigOverrides = std::function<void(ModelParams&)>;

// throws InputError on any bad choice or file. The level, the version's
// defaults, the condition, the config file and `more` are applied in that
// order, and only then are the rules, the level's board and the route built
// from the result, so every key reaches every use
RunSetup make_run_setup(const RunChoices& choices, const ConfigOverrides& more = {});

// a stylus the run owns, with the eyes of the simulated player (else none)
// and, for its trace, the player itself
struct OwnedStylus {
  std::unique_ptr<haptics::Stylus> stylus;
  player::Onlooker* onlooker = nullptr;
  const player::SimulatedPlayer* player = nullptr;
  DeviceIo io() const noexcept { return {stylus.get(), onlooker}; }
};

// the stylus named by `choices.stylus` (scripted:PATH, replay:LOG or
// simulated); throws InputError
OwnedStylus make_stylus(const RunChoices& choices, const ServoParams& params);

GameVersion parse_game(const std::string& name);

// --persona NAME; throws InputError naming the option
player::Persona persona_option(const std::string& name);

// the first event of a run's events: what was played (game, the level and
// config files with their hashes, seed, condition), so that `render` and
// `measure` can play it again (docs/events.md)
nlohmann::json run_record(const RunChoices& choices, const RunSetup& setup);

}  // namespace hb::game::app
