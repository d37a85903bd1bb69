find_package(benchmark REQUIRED CONFIG)
add_executable(bench_paper_planner bench_paper_planner.cpp)
target_compile_definitions(bench_paper_planner PRIVATE GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_paper_planner PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_dependencies(bench_paper_planner graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon graspkit_contact_margin
                 graspkit_exact_max_psi)
# A smoke run so that the benchmarks keep working; the numbers come from scripts/bench.
add_test(NAME bench.smoke COMMAND bench_paper_planner --benchmark_min_time=0.001)

# The simulator: one simulated second of the paper's grasp (issue 7; goal >= 50x real time).
add_executable(bench_sim bench_sim.cpp)
target_compile_definitions(bench_sim PRIVATE GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_sim PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_dependencies(bench_sim graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic)
add_test(NAME bench.sim_smoke COMMAND bench_sim --benchmark_min_time=0.001)
