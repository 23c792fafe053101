add_library(hb_game
  assets_dir.cpp
  atomic_file.cpp
  batch_runner.cpp
  cli.cpp
  condition.cpp
  config.cpp
  device_io.cpp
  event_log.cpp
  interrupt.cpp
  json_input.cpp
  level.cpp
  log_csv.cpp
  option_values.cpp
  output_paths.cpp
  model_params.cpp
  player_view.cpp
  realtime_runner.cpp
  recorded_run.cpp
  render_command.cpp
  replay_stylus.cpp
  frame_state.cpp
  rules.cpp
  run_command.cpp
  run_setup.cpp
  scenario.cpp
  scene_builder.cpp
  servo.cpp
  stylus_script.cpp
  summary.cpp
  text_file.cpp
  video_output.cpp)
target_include_directories(hb_game PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(hb_game PRIVATE HB_DEFAULT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
                                           HB_BUILD_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(hb_game PUBLIC hb_physics hb_haptics hb_render nlohmann_json::nlohmann_json
                              CLI11::CLI11 PRIVATE hb_warnings)

add_executable(hapticboard main.cpp)
target_link_libraries(hapticboard PRIVATE hb_game hb_warnings)
set_target_properties(hapticboard PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
