# A swarm across hosts: network namespaces on a bridge, processes started by
# hand in them, and a tshark capture of the run's discovery. Needs root (ip
# netns), nft (lossy links) and tshark. RUN_SERIAL: fourteen processes and a
# capture; two cores.
add_library(shoal_hosts_support STATIC host_lan.cpp udp_loss.cpp hand_run.cpp lan_run.cpp lossy_run.cpp
            ${PROJECT_SOURCE_DIR}/launcher/priority_check.cpp)
target_include_directories(shoal_hosts_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/launcher)
target_link_libraries(shoal_hosts_support PUBLIC shoal_system_support shoal::node
                      shoal::child_process shoal::troop_cost PRIVATE shoal::warnings)

add_executable(shoal_hosts_tests test_hosts.cpp test_leftovers.cpp test_udp_loss.cpp
               test_lossy_run.cpp wire_capture.cpp)
target_link_libraries(shoal_hosts_tests PRIVATE shoal_hosts_support GTest::gtest_main
                      shoal::warnings)
gtest_discover_tests(shoal_hosts_tests PROPERTIES LABELS netns RUN_SERIAL TRUE TIMEOUT 900
                     DISCOVERY_TIMEOUT 60)

# The fault matrix's packet-loss rows (bench/faults.sh): one run on a lossy LAN.
add_executable(shoal-test-lossy-run lossy_run_main.cpp)
target_link_libraries(shoal-test-lossy-run PRIVATE shoal_hosts_support CLI11::CLI11
                      shoal::warnings)
