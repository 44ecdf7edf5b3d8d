# shoal::comm — the only code that sees Fast DDS and the generated types.
add_library(shoal_comm STATIC convert.cpp participant.cpp run_protocol.cpp scenario_wait.cpp
            in_process.cpp wiring.cpp run_id.cpp agent_report.cpp data_dirs.cpp
            participant_names.cpp keystore.cpp security.cpp tracking_delay.cpp handshake_watch.cpp)
add_library(shoal::comm ALIAS shoal_comm)
target_include_directories(shoal_comm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_comm PUBLIC shoal::core shoal::idl spdlog::spdlog PRIVATE shoal::warnings)
