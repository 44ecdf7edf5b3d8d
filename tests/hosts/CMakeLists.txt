# A swarm across hosts: network namespaces on a bridge, processes started by
# hand in them, and a tshark capture of the run's discovery. Needs root (ip
# netns), nft (lossy links) and tshark. RUN_SERIAL: fourteen processes and a capture; two cores.
add_executable(shoal_hosts_tests test_hosts.cpp test_leftovers.cpp test_udp_loss.cpp host_lan.cpp
               udp_loss.cpp hand_run.cpp wire_capture.cpp ${PROJECT_SOURCE_DIR}/launcher/priority_check.cpp)
target_include_directories(shoal_hosts_tests PRIVATE ${PROJECT_SOURCE_DIR}/launcher)
target_link_libraries(shoal_hosts_tests PRIVATE shoal_system_support shoal::comm
                      shoal::child_process GTest::gtest_main shoal::warnings)
gtest_discover_tests(shoal_hosts_tests PROPERTIES LABELS netns RUN_SERIAL TRUE TIMEOUT 900
                     DISCOVERY_TIMEOUT 60)
