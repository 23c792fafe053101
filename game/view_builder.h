#pragma once
// Translates the game's state into the plain GameView a player sees (the
// player knows no game types). The servo composition calls it at the start of
// every tick; it knows nothing of the servo.

#include "game/condition.h"
#include "game/model_params.h"
#include "game/player/game_view.h"
#include "game/rules.h"
#include "game/sample.h"

namespace hb::game {

// the parts that never change: the board, the pits, whether the icons are
// drawn, the instructions
void init_game_view(const ModelParams& model, const RulesParams& rules,
                    const ConditionParams& condition, player::GameView& view) noexcept;

// the parts of this tick a person sees: ball, target, highlighted pit, countdown
void update_game_view(const RulesParams& rules, const Sample& sample,
                      player::GameView& view) noexcept;

// the icons' sizes as drawn, when they are drawn (VHC)
void show_role_icons(double robot_level, double human_level, player::GameView& view) noexcept;

}  // namespace hb::game
