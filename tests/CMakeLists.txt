find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# hb_add_test(NAME SOURCES... LIBS libs... [LABELS labels...] [SERIAL])
# one GoogleTest executable; each TEST becomes its own ctest entry; SERIAL
# runs its tests alone (timing-sensitive tests, so that ctest -j does not
# load the other core under them)
function(hb_add_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main hb_warnings)
  target_compile_definitions(${name} PRIVATE
    HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HB_BINARY="$<TARGET_FILE:hapticboard>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${T_LABELS}" RUN_SERIAL ${T_SERIAL})
endfunction()

add_subdirectory(physics)
add_subdirectory(haptics)
add_subdirectory(render)
# the board game, and inside it the player and the application (cli/: the program as a user runs it)
add_subdirectory(game)
add_subdirectory(arrows)

# every scenario in scenarios/ is one ctest entry (docs/scenarios.md)
file(GLOB HB_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/*.json)
foreach(scenario ${HB_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME scenario.${name} COMMAND hapticboard scenario ${scenario})
  set_tests_properties(scenario.${name} PROPERTIES LABELS scenario)
endforeach()
add_subdirectory(install)
# the sbatch script on a single-node Slurm (label slurm)
add_subdirectory(cluster)
# the analysis report and the questionnaires (label report)
add_subdirectory(report)
