hb_add_test(game_test SOURCES model_behaviour_test.cpp stylus_script_test.cpp config_test.cpp
  config_keys_test.cpp
  log_csv_test.cpp rules_test.cpp level_test.cpp servo_roles_test.cpp scenario_test.cpp LIBS hb_game)
hb_add_test(simulated_play_test SOURCES simulated_play_test.cpp LIBS hb_game LABELS player)
# its own program: it replaces malloc to count the step's allocations
hb_add_test(servo_allocation_test SOURCES servo_allocation_test.cpp LIBS hb_game)
