# libFuzzer targets, one per parser (docs/reliability.md). Built by
# scripts/fuzz with clang, the whole project compiled with
# -fsanitize=fuzzer-no-link,address,undefined; each target links libFuzzer.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HB_FUZZ needs clang (libFuzzer): use scripts/fuzz")
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "HB_FUZZ without -fsanitize=fuzzer-no-link in CMAKE_CXX_FLAGS: "
                  "the game code is not instrumented (scripts/fuzz sets it)")
endif()

set(HB_FUZZ_SMOKE_SECONDS 20 CACHE STRING "seconds of each target's ctest smoke run")
set(HB_FUZZ_SANITIZERS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

set(HB_FUZZ_TARGETS stylus_script config level scenario events frame_states datagram)
add_custom_target(hb_fuzz_all)

foreach(name ${HB_FUZZ_TARGETS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  # the datagram decoder lives in haptics: its target builds without the game
  if(name STREQUAL "datagram")
    target_link_libraries(fuzz_${name} PRIVATE hb_haptics hb_warnings)
  else()
    target_link_libraries(fuzz_${name} PRIVATE hb_app hb_warnings)
  endif()
  target_compile_options(fuzz_${name} PRIVATE ${HB_FUZZ_SANITIZERS})
  target_link_options(fuzz_${name} PRIVATE ${HB_FUZZ_SANITIZERS})
  target_compile_definitions(fuzz_${name} PRIVATE HB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(hb_fuzz_all fuzz_${name})

  # every fixed crash stays: its input is replayed once per run
  add_test(NAME fuzz.regression.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-target.sh replay $<TARGET_FILE:fuzz_${name}>
                   ${name} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
  # a short run from the seeds: fails when the target crashes
  add_test(NAME fuzz.smoke.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-target.sh run $<TARGET_FILE:fuzz_${name}>
                   ${name} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
                   ${HB_FUZZ_SMOKE_SECONDS})
  set_tests_properties(fuzz.regression.${name} fuzz.smoke.${name} PROPERTIES LABELS fuzz)
  set_tests_properties(fuzz.smoke.${name} PROPERTIES TIMEOUT 600)
endforeach()
