hb_add_test(cli_test SOURCES cli_test.cpp determinism_test.cpp render_cli_test.cpp
  failed_runs_test.cpp replay_test.cpp player_trace_test.cpp cli_harness.cpp
  LIBS hb_app)
add_dependencies(cli_test hapticboard)
# the log's formats, run, replayed, rendered and measured
hb_add_test(log_formats_cli_test SOURCES log_formats_cli_test.cpp cli_harness.cpp LIBS hb_app)
add_dependencies(log_formats_cli_test hapticboard hb_h5_delta_plugin)
# h5py reads the .delta.h5 with the build's plugin on HDF5_PLUGIN_PATH
target_compile_definitions(log_formats_cli_test PRIVATE
  HB_H5_PLUGIN_DIR="$<TARGET_FILE_DIR:hb_h5_delta_plugin>")
# real time: run alone, so that other tests do not load the second core under it
hb_add_test(realtime_cli_test SOURCES realtime_cli_test.cpp cli_harness.cpp LIBS hb_app
  LABELS realtime SERIAL)
add_dependencies(realtime_cli_test hapticboard)
# the bad-input tables: every refused input of docs/errors.md, counted
hb_add_test(bad_input_table_test SOURCES bad_input_table_test.cpp cli_harness.cpp
  bad_inputs/cli_option_cases.cpp bad_inputs/output_clash_cases.cpp bad_inputs/script_cases.cpp
  bad_inputs/config_cases.cpp bad_inputs/level_cases.cpp bad_inputs/scenario_cases.cpp
  bad_inputs/render_cases.cpp bad_inputs/study_cases.cpp LIBS hb_app LABELS bad_input)
add_dependencies(bad_input_table_test hapticboard)
# hapticboard measure: offline measures agree with the run's summary
hb_add_test(measure_cli_test SOURCES measure_cli_test.cpp cli_harness.cpp LIBS hb_app)
add_dependencies(measure_cli_test hapticboard)
# the experiment command: a few simulated participants each (about a minute)
hb_add_test(experiment_cli_test SOURCES experiment_cli_test.cpp cli_harness.cpp LIBS hb_app
  LABELS experiment)
add_dependencies(experiment_cli_test hapticboard)
# the experiment in real time, as an operator runs it (about 3 minutes of
# wall-clock play; not serial: it checks the protocol, not the timing)
hb_add_test(experiment_live_test SOURCES experiment_live_test.cpp cli_harness.cpp LIBS hb_app
  LABELS experiment realtime)
add_dependencies(experiment_live_test hapticboard)
# pandas reads the .csv.zst log as it is (python3-pandas, python3-zstandard)
hb_add_test(log_pandas_test SOURCES log_pandas_test.cpp cli_harness.cpp LIBS hb_app)
add_dependencies(log_pandas_test hapticboard)
