# Benchmarks (`make bench` runs them all through bench/run.sh).
# shoal-bench-pingpong: raw Fast DDS round trip with Shoal's profiles, the control
# loop's baseline. shoal-bench-world: Google Benchmark of World::step.
add_executable(shoal-bench-pingpong pingpong.cpp robot_state_payload.cpp self_exec.cpp)
target_link_libraries(shoal-bench-pingpong PRIVATE shoal::node CLI11::CLI11 shoal::warnings)

add_executable(shoal-bench-world world_step.cpp)
target_link_libraries(shoal-bench-world PRIVATE shoal::core benchmark::benchmark shoal::warnings)

# shoal-bench-bare: the control loop's shape over raw Fast DDS with no computation
# (null simulator + null agents), the baseline Shoal's loop rate is a ratio to.
add_executable(shoal-bench-bare bare_loop_main.cpp bare_loop_sim.cpp bare_loop_agent.cpp
               bare_loop_dds.cpp bare_loop_payload.cpp bare_loop_proc.cpp
               robot_state_payload.cpp self_exec.cpp)
target_link_libraries(shoal-bench-bare PRIVATE shoal::node shoal::child_process CLI11::CLI11
                      shoal::warnings)
