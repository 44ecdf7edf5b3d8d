add_executable(shoal-coordinator main.cpp coordinator_node.cpp)
target_link_libraries(shoal-coordinator PRIVATE shoal::comm CLI11::CLI11 shoal::warnings)
