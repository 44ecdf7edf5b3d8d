# ctest label fuzz: a short run of every libFuzzer target (docs/fuzzing.md).
# The targets need clang, so fuzz_build configures and builds them in a build
# directory of their own, <this build>-fuzz, before the three runs (a fixture).
# SHOAL_FUZZ_SECONDS: each run's length (50: about 2.5 CPU minutes in all).
if(SHOAL_SANITIZE)  # build-sanitize runs the unit and comm tests only
  return()
endif()
set(SHOAL_FUZZ_SECONDS 50 CACHE STRING "seconds of each fuzz target's run in make test")
set(fuzz_dir ${CMAKE_BINARY_DIR}-fuzz)
add_test(NAME fuzz_build
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_build.sh ${PROJECT_SOURCE_DIR} ${fuzz_dir})
set_tests_properties(fuzz_build PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_targets TIMEOUT 1200)
foreach(target fuzz_scenario fuzz_wire fuzz_report)
  add_test(NAME ${target}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_run.sh ${PROJECT_SOURCE_DIR} ${fuzz_dir}
                   ${target} ${SHOAL_FUZZ_SECONDS})
  set_tests_properties(${target} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_targets
                                            TIMEOUT 300)
endforeach()
