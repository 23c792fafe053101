# The build enforces the house's arrows (docs/architecture.md): a probe file
# that includes a header of a room its target does not link must fail to
# build, naming the header; the same probe with an allowed arrow must build
# (so that a failure cannot come from anything else). Each probe is built by
# its own ctest entry, never by the default build.
function(hb_arrow_probe name room header expect)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${src} "#include \"${header}\"\nint hb_arrow_probe_${name}() { return 0; }\n")
  add_library(arrow_${name} OBJECT EXCLUDE_FROM_ALL ${src})
  target_link_libraries(arrow_${name} PRIVATE ${room})
  add_test(NAME arrows.${name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target arrow_${name})
  if(expect STREQUAL "refused")
    set_tests_properties(arrows.${name} PROPERTIES LABELS arrows
                         PASS_REGULAR_EXPRESSION "${header}: No such file or directory")
  else()
    set_tests_properties(arrows.${name} PROPERTIES LABELS arrows)
  endif()
endfunction()

# the arrows that must not exist
hb_arrow_probe(haptics_to_game hb_haptics game/servo.h refused)
hb_arrow_probe(haptics_to_player hb_haptics game/player/game_view.h refused)
hb_arrow_probe(haptics_to_render hb_haptics render/scene.h refused)
hb_arrow_probe(physics_to_haptics hb_physics haptics/negotiation.h refused)
hb_arrow_probe(render_to_game hb_render game/frame_state.h refused)
hb_arrow_probe(render_to_physics hb_render physics/board.h refused)
hb_arrow_probe(player_to_game hb_player game/rules.h refused)
hb_arrow_probe(player_to_app hb_player game/app/run_setup.h refused)
hb_arrow_probe(game_to_app hb_game game/app/batch_runner.h refused)
# and the ones that must (the controls)
hb_arrow_probe(haptics_to_haptics hb_haptics haptics/negotiation.h allowed)
hb_arrow_probe(player_to_haptics hb_player haptics/stylus.h allowed)
hb_arrow_probe(game_to_player hb_game game/player/game_view.h allowed)
hb_arrow_probe(app_to_game hb_app game/servo.h allowed)
