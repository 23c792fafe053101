# the application around the tasks: the CLI, the runners and the device I/O,
# the logs, events and summaries, the video, the scenarios
add_library(hb_app
  atomic_file.cpp
  batch_runner.cpp
  cli.cpp
  device_io.cpp
  device_session.cpp
  event_log.cpp
  experiment_block.cpp
  experiment_command.cpp
  experiment_design.cpp
  experiment_merge.cpp
  experiment_rows.cpp
  experiment_study.cpp
  h5_delta_filter.cpp
  interrupt.cpp
  log_csv.cpp
  log_format.cpp
  log_h5.cpp
  log_reader.cpp
  log_source.cpp
  log_writer.cpp
  log_zst.cpp
  measure_command.cpp
  measures_json.cpp
  operator_console.cpp
  option_values.cpp
  output_paths.cpp
  player_trace.cpp
  questionnaire_command.cpp
  realtime_runner.cpp
  recorded_run.cpp
  render_command.cpp
  replay_stylus.cpp
  report_command.cpp
  run_command.cpp
  run_setup.cpp
  sample_reader.cpp
  scenario.cpp
  stylus_script.cpp
  summary.cpp
  trial_journal.cpp
  video_output.cpp)
hb_room(hb_app game/app)
target_compile_definitions(hb_app PRIVATE HB_VERSION="${PROJECT_VERSION}")
# CLI11 is the command line's alone; zstd and HDF5 the logs' (.csv.zst, .h5)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
target_link_libraries(hb_app PUBLIC hb_game
  PRIVATE CLI11::CLI11 PkgConfig::ZSTD PkgConfig::HDF5 hb_warnings)

# the .delta.h5 logs' filter as an HDF5 plugin, for h5py and MATLAB
# (docs/log-format.md): a module libhdf5 loads from HDF5_PLUGIN_PATH. It
# calls no HDF5 function, so it links no libhdf5: the reader's own serves it
add_library(hb_h5_delta_plugin MODULE h5_delta_filter.cpp h5_delta_plugin.cpp)
target_include_directories(hb_h5_delta_plugin PRIVATE ${PROJECT_BINARY_DIR}/rooms/hb_app
                                                      ${HDF5_INCLUDE_DIRS})
target_link_libraries(hb_h5_delta_plugin PRIVATE hb_warnings)
set_target_properties(hb_h5_delta_plugin PROPERTIES
  OUTPUT_NAME hapticboard_h5delta
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/hdf5-plugin)

add_executable(hapticboard main.cpp)
target_link_libraries(hapticboard PRIVATE hb_app hb_warnings)
set_target_properties(hapticboard PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
