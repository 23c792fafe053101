#include "game/app/run_setup.h"

#include <filesystem>
#include <stdexcept>

#include "game/app/recorded_run.h"
#include "game/app/replay_stylus.h"
#include "game/app/stylus_script.h"
#include "game/config.h"
#include "game/input_error.h"
#include "game/player/personas.h"
#include "game/player/simulated_player.h"

namespace hb::game::app {

player::Persona persona_option(const std::string& name) {
  const auto persona = player::parse_persona(name);
  if (!persona) {
    throw InputError(
        "", 0, "--persona",
        "expected novice, expert, dominant, submissive, unaware or population, got " + quote(name));
  }
  return *persona;
}

GameVersion parse_game(const std::string& name) {
  if (name == "original") return GameVersion::kOriginal;
  if (name == "modified") return GameVersion::kModified;
  throw InputError("", 0, "--game", "expected original or modified, got " + quote(name));
}

RunSetup make_run_setup(const RunChoices& c, const ConfigOverrides& more) {
  RunSetup setup;
  const std::string level_path = c.level_path.empty()
                                     ? default_level_path(c.game.value_or(GameVersion::kModified))
                                     : c.level_path;
  setup.level = load_level(level_path, c.seed);
  if (c.game && *c.game != setup.level.version) {
    throw InputError(level_path, 0, "game",
                     "the level is for the " + std::string(to_string(setup.level.version)) +
                         " game, but --game says " + std::string(to_string(*c.game)));
  }
  ModelParams& m = setup.params.model;
  m = default_params(setup.level.version);
  apply_level(setup.level, m);
  const ConditionChoices cc{parse_condition(c.condition), c.thresholds, c.practice, c.seed};
  if (!c.config_path.empty()) {
    apply_config_file(c.config_path, m);
    check_stiffness_override(m, cc.condition, c.config_path);
  }
  if (more) more(m);
  validate_params(m, c.config_path.empty() ? level_path : c.config_path);
  finish_params(m);
  // the condition's role model, the one home of K_HN and K_CN, is built
  // after the config (whose stiffness.* it takes under NG and EC)
  setup.params.condition = make_condition(cc, m);
  // the config's board and ball reach the rules, the planner and the picture
  take_board(m.board, setup.level);
  try {
    const int games = games_for_trials(setup.params.condition, c.trials);
    setup.params.rules = make_rules_params(setup.level, m, games, c.seed, c.first_order);
  } catch (const std::invalid_argument& e) {
    throw InputError(level_path, 0, "", e.what());
  }
  return setup;
}

namespace {

std::unique_ptr<player::SimulatedPlayer> make_player(const RunChoices& c, const ModelParams& m) {
  const player::Persona persona = persona_option(c.persona);
  // the simulated player moves its persona's own hand: a config's hand
  // model would reach nothing, so it is refused (m_per_u, the device's
  // mapping, does reach the player)
  const haptics::HandParams d = default_params(m.version).hand;
  const std::pair<const char*, bool> unused[] = {
      {"hand.mass_kg", m.hand.mass_kg != d.mass_kg},
      {"hand.damping_Ns_per_m", m.hand.damping_Ns_per_m != d.damping_Ns_per_m},
      {"hand.stiffness_N_per_m", m.hand.stiffness_N_per_m != d.stiffness_N_per_m}};
  for (const auto& [key, changed] : unused) {
    if (changed) {
      throw InputError(c.config_path, 0, key,
                       "applies to a scripted force stylus: --stylus simulated moves its "
                       "persona's own hand");
    }
  }
  // the subject is drawn from the run's seed: one seed, one virtual subject
  return std::make_unique<player::SimulatedPlayer>(player::draw_subject(persona, c.seed),
                                                   m.hand.m_per_u, m.negotiation.dt_s,
                                                   m.board.ball_start_u);
}

}  // namespace

OwnedStylus make_stylus(const RunChoices& c, const ServoParams& params) {
  const ModelParams& m = params.model;
  OwnedStylus s;
  if (c.stylus == "simulated") {
    auto player = make_player(c, m);
    s.onlooker = player.get();
    s.player = player.get();
    s.stylus = std::move(player);
    return s;
  }
  const std::string replay = "replay:";
  if (c.stylus.rfind(replay, 0) == 0 && c.stylus.size() > replay.size()) {
    s.stylus = std::make_unique<ReplayStylus>(c.stylus.substr(replay.size()), m.negotiation.dt_s);
    return s;
  }
  const std::string prefix = "scripted:";
  if (c.stylus.rfind(prefix, 0) != 0 || c.stylus.size() == prefix.size()) {
    throw InputError(
        "", 0, "--stylus",
        "expected scripted:PATH, replay:LOG, simulated or udp:PORT, got " + quote(c.stylus));
  }
  haptics::StylusScript script = load_stylus_script(c.stylus.substr(prefix.size()));
  s.stylus = std::make_unique<haptics::ScriptedStylus>(std::move(script), m.hand,
                                                       m.negotiation.dt_s, m.board.ball_start_u);
  return s;
}

namespace {

// render may run from another folder
std::string absolute_path(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

nlohmann::json run_record(const RunChoices& c, const RunSetup& setup) {
  nlohmann::json r = {{"t", 0.0},
                      {"type", "run"},
                      {"game", to_string(setup.level.version)},
                      {"level_file", absolute_path(setup.level.source)},
                      {"level_hash", file_hash(setup.level.source)},
                      {"seed", c.seed},
                      {"condition", c.condition}};
  if (!c.config_path.empty()) {
    r["config_file"] = absolute_path(c.config_path);
    r["config_hash"] = file_hash(c.config_path);
  }
  // an experiment's later blocks start at a later target order
  if (c.first_order != 0) r["first_order"] = c.first_order;
  return r;
}

}  // namespace hb::game::app
