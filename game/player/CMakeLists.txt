# the simulated participant (docs/simulated-player.md): it sees the view the
# game builds (game_view.h) and moves a stylus; it includes no game header
add_library(hb_player simulated_player.cpp personas.cpp population.cpp)
hb_room(hb_player game/player)
target_link_libraries(hb_player PUBLIC hb_haptics PRIVATE hb_warnings)
