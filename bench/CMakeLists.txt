# Benchmarks (`make bench` runs them all through bench/run.sh).
# shoal-bench-pingpong: raw Fast DDS round trip with Shoal's profiles, the control
# loop's baseline. shoal-bench-world: Google Benchmark of World::step.
add_executable(shoal-bench-pingpong pingpong.cpp)
target_link_libraries(shoal-bench-pingpong PRIVATE shoal::comm CLI11::CLI11 shoal::warnings)

add_executable(shoal-bench-world world_step.cpp)
target_link_libraries(shoal-bench-world PRIVATE shoal::core benchmark::benchmark shoal::warnings)
