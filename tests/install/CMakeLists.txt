# Install tests: `cmake --install` into a scratch prefix, then the installed
# programs run from outside the source and build trees, watched by strace; and
# the .deb `cpack -G DEB` makes (dpkg-dev's dpkg-shlibdeps for its Depends).
find_program(SHOAL_STRACE_EXECUTABLE strace)
add_executable(shoal_install_tests test_install.cpp test_deb_package.cpp traced_run.cpp
               installed_tree.cpp)
target_link_libraries(shoal_install_tests PRIVATE shoal_system_support shoal::node GTest::gtest_main
                      shoal::warnings)
target_include_directories(shoal_install_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Tests may name the trees: they check that the installed programs do not.
target_compile_definitions(shoal_install_tests PRIVATE
  SHOAL_BUILD_DIR="${PROJECT_BINARY_DIR}"
  SHOAL_CMAKE="${CMAKE_COMMAND}"
  SHOAL_CPACK="${CMAKE_CPACK_COMMAND}"
  SHOAL_STRACE="${SHOAL_STRACE_EXECUTABLE}")
gtest_discover_tests(shoal_install_tests PROPERTIES LABELS install TIMEOUT 300 DISCOVERY_TIMEOUT 60)
