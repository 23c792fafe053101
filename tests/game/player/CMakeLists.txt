hb_add_test(simulated_player_test SOURCES simulated_player_test.cpp LIBS hb_player LABELS player)
