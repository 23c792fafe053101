hb_add_test(simulated_player_test SOURCES simulated_player_test.cpp LIBS hb_player LABELS player)
# the population of participants and its persona regions
hb_add_test(personas_test SOURCES personas_test.cpp LIBS hb_player LABELS player)
