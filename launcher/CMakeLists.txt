add_executable(shoal main.cpp run_command.cpp faults.cpp child_process.cpp paths.cpp summary.cpp
               priority_check.cpp sweep_command.cpp sweep_many.cpp)
target_link_libraries(shoal PRIVATE shoal::comm CLI11::CLI11 nlohmann_json::nlohmann_json shoal::warnings)
target_compile_definitions(shoal PRIVATE SHOAL_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
