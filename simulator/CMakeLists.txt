# The simulator's parts that need no DDS, unit-tested on their own.
add_library(shoal_sim_parts STATIC command_watchdog.cpp coordinator_silence.cpp)
target_include_directories(shoal_sim_parts INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_sim_parts PUBLIC shoal::core nlohmann_json::nlohmann_json
                      PRIVATE shoal::warnings)
add_library(shoal::sim_parts ALIAS shoal_sim_parts)

add_executable(shoal-sim main.cpp sim_command_line.cpp sim_node.cpp sim_finish.cpp command_binding.cpp)
target_link_libraries(shoal-sim PRIVATE shoal::node shoal::sim_parts shoal::warnings)
