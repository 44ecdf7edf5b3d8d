# Comm tests: real Fast DDS, in one process (two or more participants in it).
# Each discovered test runs as its own process under ctest, on a domain id
# derived from its pid (tests/support/test_domain.h), so tests run in parallel.
add_executable(shoal_comm_tests test_partitions.cpp test_wire_validation.cpp test_shm_ports.cpp
                                test_agent_report.cpp test_participant_identity.cpp
                                test_foreign_shm_port.cpp test_malformed_sample.cpp shm_cleanup.cpp)
target_link_libraries(shoal_comm_tests PRIVATE shoal::node shoal::child_process shoal::warnings
                      nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(shoal_comm_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(shoal_comm_tests PRIVATE SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SHOAL_BINARY_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
# The foreign program whose shared-memory ports the clean-up must leave alone.
add_dependencies(shoal_comm_tests shoal-test-foreign-fastdds)
gtest_discover_tests(shoal_comm_tests PROPERTIES LABELS comm TIMEOUT 30 DISCOVERY_TIMEOUT 60)
