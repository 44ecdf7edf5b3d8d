# shoal::core — pure C++20 + Eigen (+ CGAL in geometry/hull.cpp): no DDS.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shoal_core STATIC ${core_sources})
add_library(shoal::core ALIAS shoal_core)
target_include_directories(shoal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE shoal::warnings yaml-cpp CGAL::CGAL)
