find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: core, and the processes' parts that need no DDS (the simulator's
# command watchdog, the coordinator's choice of stamp). One executable, one
# ctest entry per test.
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(shoal_unit_tests ${unit_sources})
target_link_libraries(shoal_unit_tests PRIVATE shoal::core shoal::sim_parts shoal::coordinator_parts
                      shoal::troop_cost
                      shoal::warnings GTest::gtest_main)
target_include_directories(shoal_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(shoal_unit_tests PRIVATE
  SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(shoal_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/comm/CMakeLists.txt)
  add_subdirectory(comm)
endif()
add_subdirectory(interop)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/system/CMakeLists.txt)
  add_subdirectory(system)
endif()
add_subdirectory(hosts)
add_subdirectory(install)
add_subdirectory(containers)
add_subdirectory(statistics)
add_subdirectory(security)
add_subdirectory(fuzz)
