# The libFuzzer targets (SHOAL_FUZZ=ON, clang; cmake/ShoalSanitizers.cmake sets
# the flags): tests/fuzz/fuzz_build.sh configures build-fuzz and builds only
# these, so only what they call is compiled. shoal_fuzz_core: those of core's
# sources the linker picks from shoal_core for them (not hull.cpp and its
# CGAL, the slowest to compile), so that make test's fuzz build stays short:
# every file of core/scenario (the loader is spread over them), and the few
# others listed. A change to core that needs another one fails fuzz_build's
# link: add it here.
set(fuzz_core_sources
    control/drive.cpp control/flocking.cpp control/sbc.cpp formation/formation.cpp
    geometry/polyline.cpp method/arbitration.cpp method/bypass_lane.cpp method/claim.cpp
    method/lobe_succession.cpp method/lobe_yield.cpp method/lorenz.cpp method/risk.cpp
    method/troop_plan.cpp method/way_separation.cpp text/number_text.cpp world/recording.cpp)
list(TRANSFORM fuzz_core_sources PREPEND ${PROJECT_SOURCE_DIR}/core/)
file(GLOB fuzz_scenario_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/scenario/*.cpp)
add_library(shoal_fuzz_core STATIC ${fuzz_core_sources} ${fuzz_scenario_sources})
target_include_directories(shoal_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(shoal_fuzz_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp shoal::warnings)

# The four comm files with a from_msg in them.
add_library(shoal_fuzz_wire STATIC ${PROJECT_SOURCE_DIR}/comm/convert.cpp
            ${PROJECT_SOURCE_DIR}/comm/run_protocol.cpp ${PROJECT_SOURCE_DIR}/comm/run_id.cpp
            ${PROJECT_SOURCE_DIR}/comm/agent_report.cpp)
target_include_directories(shoal_fuzz_wire PUBLIC ${PROJECT_SOURCE_DIR}/comm)
target_link_libraries(shoal_fuzz_wire PUBLIC shoal_fuzz_core shoal::idl spdlog::spdlog
                      PRIVATE shoal::warnings)

foreach(target fuzz_scenario fuzz_wire fuzz_report)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE shoal::warnings)
  target_compile_definitions(${target} PRIVATE SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(fuzz_scenario PRIVATE shoal_fuzz_core)
target_link_libraries(fuzz_wire PRIVATE shoal_fuzz_wire)
target_link_libraries(fuzz_report PRIVATE shoal_report_reader)

add_executable(make_wire_corpus make_wire_corpus.cpp)
target_link_libraries(make_wire_corpus PRIVATE shoal_fuzz_wire shoal::warnings)
target_compile_definitions(make_wire_corpus PRIVATE SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
