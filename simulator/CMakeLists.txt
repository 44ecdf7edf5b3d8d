add_executable(shoal-sim main.cpp sim_node.cpp command_binding.cpp)
target_link_libraries(shoal-sim PRIVATE shoal::comm CLI11::CLI11 shoal::warnings)
