# shoal::core — pure C++20 + Eigen (+ CGAL in geometry/hull.cpp): no DDS.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(shoal_core STATIC ${core_sources})
add_library(shoal::core ALIAS shoal_core)
# World::step is the simulator's whole tick at scale; -O3 keeps IEEE semantics
# (no contraction, no reassociation), so its bits are those of -O2.
set_source_files_properties(world/world.cpp PROPERTIES COMPILE_OPTIONS -O3)
target_include_directories(shoal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shoal_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE shoal::warnings yaml-cpp CGAL::CGAL)
