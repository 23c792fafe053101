# the board game: its rules, levels, conditions, the servo composition, and
# what it shows (the player's view, the picture's scene)
add_library(hb_game
  assets_dir.cpp
  condition.cpp
  config.cpp
  frame_state.cpp
  json_input.cpp
  level.cpp
  measures.cpp
  model_params.cpp
  role_tables.cpp
  rules.cpp
  scene_builder.cpp
  servo.cpp
  text_file.cpp
  view_builder.cpp)
hb_room(hb_game game HEADER_BY_HEADER)
target_compile_definitions(hb_game PRIVATE HB_DEFAULT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
                                           HB_BUILD_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(hb_game PUBLIC hb_physics hb_haptics hb_render hb_player
                              nlohmann_json::nlohmann_json PRIVATE hb_warnings)
