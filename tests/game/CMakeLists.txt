hb_add_test(game_test SOURCES config_test.cpp rules_test.cpp level_test.cpp measures_test.cpp
  LIBS hb_game)
# the servo's behaviour, runs set up and played through the application
hb_add_test(servo_test SOURCES model_behaviour_test.cpp servo_roles_test.cpp LIBS hb_app)
hb_add_test(simulated_play_test SOURCES simulated_play_test.cpp LIBS hb_app LABELS player)
# the player perceives the view and the force, nothing else (issue 13)
hb_add_test(player_perception_test SOURCES player_perception_test.cpp LIBS hb_app LABELS player)
# its own program: it replaces malloc to count the step's allocations
hb_add_test(servo_allocation_test SOURCES servo_allocation_test.cpp LIBS hb_app)
# role exchange and threshold estimators with the thesis's tables (docs/roles.md)
hb_add_test(role_exchange_test SOURCES role_exchange_test.cpp LIBS hb_game LABELS roles)
hb_add_test(force_statistics_test SOURCES force_statistics_test.cpp LIBS hb_game LABELS roles)

add_subdirectory(player)
add_subdirectory(app)
