# System tests: real processes through the launcher, asserting on run reports.
add_library(shoal_system_support STATIC run_support.cpp coordinator_checks.cpp command.cpp)
target_include_directories(shoal_system_support PUBLIC ${PROJECT_SOURCE_DIR}/tests/support
                           ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_system_support PUBLIC nlohmann_json::nlohmann_json GTest::gtest
                      PRIVATE shoal::core shoal::warnings)
target_compile_definitions(shoal_system_support PUBLIC
  SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHOAL_BINARY_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(shoal_system_support shoal shoal-sim shoal-agent shoal-coordinator
                 shoal-test-foreign-fastdds shoal-test-cyclone)

# The realtime tests run alone (RUN_SERIAL): a realtime run keeps to the wall
# clock, and beside lockstep tests hogging both cores its agents miss ticks and
# its command watchdog stops robots, so whether it arrives would depend on the
# load. They assert on the outcome only, never on the rate achieved.
file(GLOB system_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM system_sources ${CMAKE_CURRENT_SOURCE_DIR}/test_realtime.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/test_many_troops.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/test_hundred_processes.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/test_monitor.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/test_faults.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/test_strangers.cpp)
add_executable(shoal_system_tests ${system_sources})
target_link_libraries(shoal_system_tests PRIVATE shoal_system_support shoal::child_process GTest::gtest_main
                      shoal::warnings)
gtest_discover_tests(shoal_system_tests PROPERTIES LABELS system TIMEOUT 600 DISCOVERY_TIMEOUT 60)

add_executable(shoal_realtime_tests test_realtime.cpp)
target_link_libraries(shoal_realtime_tests PRIVATE shoal_system_support GTest::gtest_main shoal::warnings)
gtest_discover_tests(shoal_realtime_tests PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 600
                     DISCOVERY_TIMEOUT 60)

# Faults survived (docs/faults.md): their own program, so `ctest -L system -R Faults`
# (and the fault matrix's author) can build and run them without the rest. In
# parallel with the others: the stalls' outcomes have seconds of margin.
add_executable(shoal_fault_tests test_faults.cpp)
target_link_libraries(shoal_fault_tests PRIVATE shoal_system_support GTest::gtest_main shoal::warnings)
gtest_discover_tests(shoal_fault_tests PROPERTIES LABELS system TIMEOUT 600 DISCOVERY_TIMEOUT 60)

# Six and eight troops over DDS (8 and 10 processes a run), and 98 robot
# processes: one at a time, nothing beside it; two at once on 2 cores took 15
# times as long.
add_executable(shoal_swarm_tests test_many_troops.cpp test_hundred_processes.cpp)
target_link_libraries(shoal_swarm_tests PRIVATE shoal_system_support GTest::gtest_main shoal::warnings)
gtest_discover_tests(shoal_swarm_tests PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 600
                     DISCOVERY_TIMEOUT 60)

# shoal monitor watches realtime runs: alone, as the realtime test.
add_executable(shoal_monitor_tests test_monitor.cpp)
# The Prometheus test scrapes /metrics with cpp-httplib's client (pkg-config only in Debian).
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib_client REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(shoal_monitor_tests PRIVATE shoal_system_support shoal::child_process
                      PkgConfig::httplib_client GTest::gtest_main shoal::warnings)
gtest_discover_tests(shoal_monitor_tests PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 600
                     DISCOVERY_TIMEOUT 60)

# Two runs and a dozen strangers on one domain (test_strangers.cpp): alone, as
# the realtime test; it removes the closed ports its strangers leave (shoal::node).
add_executable(shoal_strangers_tests test_strangers.cpp)
target_link_libraries(shoal_strangers_tests PRIVATE shoal_system_support shoal::child_process
                      shoal::node GTest::gtest_main shoal::warnings)
add_dependencies(shoal_strangers_tests shoal-test-secure-stranger)
gtest_discover_tests(shoal_strangers_tests PROPERTIES LABELS system RUN_SERIAL TRUE TIMEOUT 600
                     DISCOVERY_TIMEOUT 60)
