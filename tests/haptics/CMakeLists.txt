hb_add_test(negotiation_test SOURCES negotiation_test.cpp scripted_stylus_test.cpp
  controller_path_test.cpp LIBS hb_haptics)
# real-time servo pieces (docs/realtime.md); the threaded ones also run under TSAN (scripts/test-tsan)
hb_add_test(force_safety_test SOURCES force_safety_test.cpp LIBS hb_haptics)
hb_add_test(ring_test SOURCES ring_test.cpp LIBS hb_haptics LABELS threads)
hb_add_test(realtime_test SOURCES realtime_test.cpp LIBS hb_haptics LABELS threads SERIAL)
hb_add_test(udp_device_test SOURCES udp_device_test.cpp LIBS hb_haptics LABELS threads)
# the VHC cues (docs/roles.md); the role exchange with the thesis's tables is in tests/game
hb_add_test(cues_test SOURCES cues_test.cpp LIBS hb_haptics LABELS roles)
hb_add_test(path_planner_test SOURCES path_planner_test.cpp LIBS hb_haptics LABELS player)
# the arm of a simulated person at the device (docs/simulated-player.md "The arm")
hb_add_test(arm_model_test SOURCES arm_model_test.cpp LIBS hb_haptics LABELS player)
hb_add_test(negotiation_habits_test SOURCES negotiation_habits_test.cpp LIBS hb_haptics LABELS player)
