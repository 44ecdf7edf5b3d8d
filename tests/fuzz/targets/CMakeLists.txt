# The libFuzzer targets (SHOAL_FUZZ=ON, clang; cmake/ShoalSanitizers.cmake sets
# the flags): tests/fuzz/smoke.sh and tests/fuzz/run.sh configure build-fuzz and
# build only these, so only what they call is compiled: shoal_core, the
# generated types, the four comm files with from_msg in them, and the report reader.
add_library(shoal_fuzz_wire STATIC ${PROJECT_SOURCE_DIR}/comm/convert.cpp
            ${PROJECT_SOURCE_DIR}/comm/run_protocol.cpp ${PROJECT_SOURCE_DIR}/comm/run_id.cpp
            ${PROJECT_SOURCE_DIR}/comm/agent_report.cpp)
target_include_directories(shoal_fuzz_wire PUBLIC ${PROJECT_SOURCE_DIR}/comm)
target_link_libraries(shoal_fuzz_wire PUBLIC shoal::core shoal::idl spdlog::spdlog
                      PRIVATE shoal::warnings)

foreach(target fuzz_scenario fuzz_wire fuzz_report)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE shoal::warnings)
  target_compile_definitions(${target} PRIVATE SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(fuzz_scenario PRIVATE shoal::core)
target_link_libraries(fuzz_wire PRIVATE shoal_fuzz_wire)
target_link_libraries(fuzz_report PRIVATE shoal_report_reader)

add_executable(make_wire_corpus make_wire_corpus.cpp)
target_link_libraries(make_wire_corpus PRIVATE shoal_fuzz_wire shoal::warnings)
target_compile_definitions(make_wire_corpus PRIVATE SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
