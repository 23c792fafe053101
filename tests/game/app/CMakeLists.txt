hb_add_test(app_test SOURCES config_keys_test.cpp log_csv_test.cpp scenario_test.cpp
  stylus_script_test.cpp experiment_design_test.cpp operator_console_test.cpp
  trial_journal_test.cpp experiment_rows_test.cpp LIBS hb_app)
# the log's three formats (.csv, .csv.zst, .h5) and their one reader source
hb_add_test(log_formats_test SOURCES log_formats_test.cpp LIBS hb_app)
# the program as a user runs it
add_subdirectory(cli)
# the .delta.h5 logs' HDF5 filter, alone and through libhdf5
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
hb_add_test(h5_delta_filter_test SOURCES h5_delta_filter_test.cpp LIBS hb_app PkgConfig::HDF5)
