cmake_minimum_required(VERSION 3.25)
project(hapticboard VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HB_BUILD_TESTS "Build the test suite" ON)
option(HB_BUILD_BENCH "Build the benchmarks" ON)
# libFuzzer targets for the parsers (tests/fuzz, docs/reliability.md); built by scripts/fuzz
option(HB_FUZZ "Build the fuzz targets (clang) instead of the tests and benchmarks" OFF)
if(HB_FUZZ)
  set(HB_BUILD_TESTS OFF)
  set(HB_BUILD_BENCH OFF)
endif()

find_package(box2d CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

# warnings for our own targets only
add_library(hb_warnings INTERFACE)
target_compile_options(hb_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wsign-conversion)
# results must not depend on whether the compiler fuses a*b+c into one
# rounding (an FMA): contraction off for every target of ours (docs/architecture.md)
add_compile_options(-ffp-contract=off)

# The house (docs/architecture.md): one library per room, and each room's
# headers reachable only through an include folder of its own in the build
# tree, so that a file can include only the rooms its target links. A room
# whose folder holds sub-rooms (game/) links its headers one by one, so that
# game/app/ and game/player/ stay out of its folder. tests/arrows proves it.
function(hb_room target folder)
  cmake_parse_arguments(R "HEADER_BY_HEADER" "" "" ${ARGN})
  set(root ${PROJECT_BINARY_DIR}/rooms/${target})
  if(R_HEADER_BY_HEADER)
    file(MAKE_DIRECTORY ${root}/${folder})
    file(GLOB headers CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/${folder}
         ${PROJECT_SOURCE_DIR}/${folder}/*.h)
    foreach(h ${headers})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder}/${h} ${root}/${folder}/${h} SYMBOLIC)
    endforeach()
  else()
    get_filename_component(parent ${root}/${folder} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC ${root})
endfunction()

add_subdirectory(physics)
add_subdirectory(haptics)
add_subdirectory(render)
add_subdirectory(game/player)
add_subdirectory(game)
add_subdirectory(game/app)

if(HB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HB_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

# cmake --install: the program into <prefix>/bin, the assets into
# <prefix>/share/hapticboard/assets (README.md "Install"); game/assets_dir.cpp
# finds them from the running program through HB_ASSETS_FROM_BINDIR
include(GNUInstallDirs)
file(RELATIVE_PATH HB_ASSETS_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/hapticboard/assets)
target_compile_definitions(hb_game PRIVATE HB_ASSETS_FROM_BINDIR="${HB_ASSETS_FROM_BINDIR}")
install(TARGETS hapticboard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# the .delta.h5 logs' HDF5 filter plugin, for HDF5_PLUGIN_PATH (docs/log-format.md)
install(TARGETS hb_h5_delta_plugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hdf5/plugin)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hapticboard/assets)
# the report's R code beside the assets (game/app/report_command.h finds it there)
install(DIRECTORY scripts/analysis/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hapticboard/scripts/analysis)
