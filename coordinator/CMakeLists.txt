# The coordinator's parts that need no DDS, unit-tested on their own.
add_library(shoal_coordinator_parts STATIC stamp_choice.cpp)
target_include_directories(shoal_coordinator_parts INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_coordinator_parts PUBLIC shoal::core PRIVATE shoal::warnings)
add_library(shoal::coordinator_parts ALIAS shoal_coordinator_parts)

add_executable(shoal-coordinator main.cpp coordinator_command_line.cpp coordinator_node.cpp)
target_link_libraries(shoal-coordinator PRIVATE shoal::node shoal::coordinator_parts
                      shoal::warnings)
