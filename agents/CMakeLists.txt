add_executable(shoal-agent main.cpp agent_command_line.cpp agent_node.cpp)
target_link_libraries(shoal-agent PRIVATE shoal::node shoal::warnings)
