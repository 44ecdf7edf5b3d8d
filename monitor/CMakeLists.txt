# shoal monitor: what it knows and how it shows it (no DDS: shoal_monitor_state),
# and the DDS participant and subcommand around it (shoal_monitor, linked
# into the launcher).
find_package(PkgConfig REQUIRED)
# Debian's libcpp-httplib-dev ships a pkg-config file, no CMake package.
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(shoal_monitor_state STATIC monitor_state.cpp render_table.cpp render_json.cpp
            render_prometheus.cpp)
target_include_directories(shoal_monitor_state PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# shoal::core for core/text's number formatter only.
target_link_libraries(shoal_monitor_state PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE shoal::core shoal::warnings)

add_library(shoal_monitor STATIC monitor_node.cpp monitor_command.cpp)
add_library(shoal::monitor ALIAS shoal_monitor)
target_link_libraries(shoal_monitor PUBLIC shoal_monitor_state shoal::node
                      PRIVATE PkgConfig::httplib shoal::warnings)

if(SHOAL_BUILD_TESTS)
  enable_testing()  # the top file enables it after the programs; these register here
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(shoal_monitor_unit_tests test_monitor_state.cpp test_render.cpp)
  target_link_libraries(shoal_monitor_unit_tests PRIVATE shoal_monitor_state GTest::gtest_main
                        shoal::warnings)
  gtest_discover_tests(shoal_monitor_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
