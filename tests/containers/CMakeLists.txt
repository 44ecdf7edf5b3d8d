# Shoal in podman containers: the image built from the installed tree
# (deploy/containers/build-image.sh), a run of four-way in one container per
# process on an internal network, and the compose files `shoal compose` writes
# checked by podman-compose and docker-compose. RUN_SERIAL: fourteen containers
# on two cores want the machine to themselves.
add_executable(shoal_container_tests test_compose_file.cpp test_container_run.cpp
               container_support.cpp)
target_link_libraries(shoal_container_tests PRIVATE shoal_system_support yaml-cpp
                      GTest::gtest_main shoal::warnings)
target_compile_definitions(shoal_container_tests PRIVATE
  SHOAL_BUILD_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(shoal_container_tests PROPERTIES LABELS container RUN_SERIAL TRUE
                     TIMEOUT 1200 DISCOVERY_TIMEOUT 60)
