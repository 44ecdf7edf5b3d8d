# shoal::node — what every Shoal program does around its DDS participant:
# its command line's shared options and checks (CLI11), its logger, its stop
# on a signal, the run loop the agent and the coordinator share, and the
# clean-up of the shared-memory files Fast DDS leaves behind.
add_library(shoal_node STATIC process_setup.cpp cli_checks.cpp security_options.cpp shm_ports.cpp
            mapped_files.cpp node_rounds.cpp node_main.cpp)
add_library(shoal::node ALIAS shoal_node)
target_include_directories(shoal_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_node PUBLIC shoal::comm CLI11::CLI11 PRIVATE shoal::warnings)
