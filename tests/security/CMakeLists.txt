# DDS-Security (docs/security.md).
# Unit: who may command a robot (the simulator's binding), what each identity
# of a keystore is granted and how its permissions say it.
add_executable(shoal_security_unit_tests test_command_binding.cpp test_keys_plan.cpp
               ${PROJECT_SOURCE_DIR}/simulator/command_binding.cpp
               ${PROJECT_SOURCE_DIR}/launcher/keys_plan.cpp
               ${PROJECT_SOURCE_DIR}/launcher/keys_xml.cpp)
target_include_directories(shoal_security_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/simulator
                           ${PROJECT_SOURCE_DIR}/launcher)
target_compile_definitions(shoal_security_unit_tests PRIVATE SHOAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shoal_security_unit_tests PRIVATE shoal::comm GTest::gtest_main shoal::warnings)
gtest_discover_tests(shoal_security_unit_tests PROPERTIES LABELS security
                     DISCOVERY_TIMEOUT 60)

# A participant beside a run: a hijacker, an outsider, a prober of partitions.
add_executable(shoal-test-intruder intruder.cpp)
target_link_libraries(shoal-test-intruder PRIVATE shoal::node nlohmann_json::nlohmann_json
                      shoal::warnings)

# Two runs (unsecured, secure) with intruders and a tshark capture, shared by
# every check: one ctest entry, so they are run once. Root for the capture.
add_executable(shoal_security_tests test_secure_run.cpp ${PROJECT_SOURCE_DIR}/tests/hosts/wire_capture.cpp)
target_include_directories(shoal_security_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/hosts)
target_link_libraries(shoal_security_tests PRIVATE shoal_system_support shoal::core
                      shoal::child_process GTest::gtest_main shoal::warnings)
add_dependencies(shoal_security_tests shoal-test-intruder shoal shoal-sim shoal-agent)
add_test(NAME security.runs COMMAND shoal_security_tests)
set_tests_properties(security.runs PROPERTIES LABELS security TIMEOUT 600)

# Seven secure agents started at once (every agent of a run joins).
add_executable(shoal_secure_start_tests test_secure_start.cpp)
target_link_libraries(shoal_secure_start_tests PRIVATE shoal_system_support GTest::gtest_main
                      shoal::warnings)
add_dependencies(shoal_secure_start_tests shoal shoal-sim shoal-agent)
add_test(NAME security.start COMMAND shoal_secure_start_tests)
set_tests_properties(security.start PROPERTIES LABELS security TIMEOUT 300)
