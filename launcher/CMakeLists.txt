# Child processes with their output in a log file: the launcher's, and the bare
# loop's Discovery Server (bench/).
add_library(shoal_child_process STATIC child_process.cpp)
target_include_directories(shoal_child_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_child_process PRIVATE shoal::warnings)
add_library(shoal::child_process ALIAS shoal_child_process)

# What `shoal report` reads and prints, without DDS (tests/fuzz feeds it bytes).
add_library(shoal_report_reader STATIC report_reader.cpp summary.cpp)
target_include_directories(shoal_report_reader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_report_reader PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE shoal::core shoal::warnings)

# What a meeting cost each troop against its solo run: pure, unit-tested.
add_library(shoal_troop_cost STATIC troop_cost.cpp)
target_include_directories(shoal_troop_cost PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_troop_cost PUBLIC shoal::core nlohmann_json::nlohmann_json
                      PRIVATE shoal::warnings)
add_library(shoal::troop_cost ALIAS shoal_troop_cost)

add_executable(shoal main.cpp run_cli.cpp run_command.cpp run_plan.cpp run_supervise.cpp
               run_reap.cpp faults.cpp exit_record.cpp paths.cpp priority_check.cpp
               sweep_cli.cpp sweep_command.cpp sweep_grid.cpp sweep_cell.cpp sweep_confirm.cpp
               sweep_tables.cpp sweep_cost.cpp sweep_many.cpp compose_command.cpp
               keys_command.cpp keys_openssl.cpp keys_plan.cpp keys_xml.cpp run_secure.cpp
               shm_clean_command.cpp)
target_link_libraries(shoal PRIVATE shoal_report_reader shoal::troop_cost shoal::node shoal::monitor
                      shoal::child_process shoal::sim_parts CLI11::CLI11
                      nlohmann_json::nlohmann_json yaml-cpp shoal::warnings)
