find_package(benchmark CONFIG REQUIRED)

# hb_add_bench(NAME SOURCES... LIBS libs...): a Google Benchmark program
function(hb_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark hb_warnings)
  target_compile_definitions(${name} PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

hb_add_bench(bench_servo SOURCES bench_servo.cpp LIBS hb_app)
hb_add_bench(bench_roles SOURCES bench_roles.cpp LIBS hb_app)
hb_add_bench(bench_realtime SOURCES bench_realtime.cpp LIBS hb_app)
hb_add_bench(bench_render SOURCES bench_render.cpp LIBS hb_render)
hb_add_bench(bench_player SOURCES bench_player.cpp LIBS hb_app)
hb_add_bench(bench_experiment SOURCES bench_experiment.cpp LIBS hb_app)
