find_package(benchmark REQUIRED CONFIG)
add_executable(bench_paper_planner bench_paper_planner.cpp)
target_compile_definitions(bench_paper_planner PRIVATE GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_paper_planner PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_dependencies(bench_paper_planner graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon graspkit_contact_margin
                 graspkit_exact_max_psi)
# A smoke run so that the benchmarks keep working; the numbers come from scripts/bench.
add_test(NAME bench.smoke COMMAND bench_paper_planner --benchmark_min_time=0.001)

add_executable(bench_hand bench_hand.cpp)
target_compile_definitions(bench_hand PRIVATE GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_hand PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_dependencies(bench_hand graspkit_fixed graspkit_pinv_polygon graspkit_contact_margin
                 graspkit_ik_analytic graspkit_ik_nlopt graspkit_actuator_sim)
add_test(NAME bench.hand.smoke COMMAND bench_hand --benchmark_min_time=0.001
         --benchmark_filter=-BM_PalmSearch)

add_executable(bench_servo bench_servo.cpp)
target_link_libraries(bench_servo PRIVATE graspkit::herkulex benchmark::benchmark graspkit_warnings)
add_test(NAME bench.servo_smoke COMMAND bench_servo --benchmark_min_time=0.001)

add_executable(bench_contacts bench_contacts.cpp)
target_compile_definitions(bench_contacts PRIVATE GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_contacts PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_dependencies(bench_contacts graspkit_pinv_polygon graspkit_contact_margin)
add_test(NAME bench.contacts_smoke COMMAND bench_contacts --benchmark_min_time=0.001
         --benchmark_filter=-BM_RankAllTriples)

# The simulator: one simulated second of the paper's grasp (issue 7; goal >= 50x real time).
add_executable(bench_sim bench_sim.cpp)
target_compile_definitions(bench_sim PRIVATE GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_sim PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
target_compile_definitions(bench_sim PRIVATE
  GRASPKIT_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/../shared/objects")
add_dependencies(bench_sim graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic
                 # the spatial lift: configs/spatial_auto.yaml's stages
                 graspkit_surface_sampler graspkit_min_force graspkit_ferrari_canny
                 graspkit_spatial_max_psi graspkit_spatial_margin)
add_test(NAME bench.sim_smoke COMMAND bench_sim --benchmark_min_time=0.001)
if(GRASPKIT_HAVE_MUJOCO)
  # The mujoco actuator's second beside sim's (issue 15).
  target_link_libraries(bench_sim PRIVATE graspkit_mujoco_world)
  target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/plugins/actuator/mujoco)
  target_compile_definitions(bench_sim PRIVATE GRASPKIT_HAVE_MUJOCO)
endif()

# graspkit compare (issue 9): one cell of the headline experiment per planner.
add_executable(bench_compare bench_compare.cpp)
target_compile_definitions(bench_compare PRIVATE GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_compare PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_dependencies(bench_compare graspkit_fixed graspkit_pinv_polygon graspkit_exact_max_psi
                 graspkit_ipopt_max_psi graspkit_nlopt_max_psi graspkit_contact_margin
                 graspkit_ferrari_canny graspkit_monte_carlo_contact graspkit_ik_analytic)
add_test(NAME bench.compare_smoke COMMAND bench_compare --benchmark_min_time=0.001)

# Spatial force planners (docs/spatial.md).
add_executable(bench_spatial_forces bench_spatial_forces.cpp)
target_link_libraries(bench_spatial_forces PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_dependencies(bench_spatial_forces graspkit_ipopt_max_psi)  # BM_IpoptMaxPsi loads it
add_test(NAME bench.spatial_forces_smoke COMMAND bench_spatial_forces --benchmark_min_time=0.001)

# The spatial indices (issue 18): 6-D epsilon, spatial monte_carlo_contact on the YCB scans.
add_executable(bench_spatial_index bench_spatial_index.cpp)
target_compile_definitions(bench_spatial_index PRIVATE
  GRASPKIT_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/../shared/objects")
target_link_libraries(bench_spatial_index PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_test(NAME bench.spatial_index_smoke COMMAND bench_spatial_index --benchmark_min_time=0.001
         --benchmark_filter=-BM_SpatialMonteCarlo_Ycb/[cmp])

# Contact selection on a 16k-triangle YCB scan (issue 19): the selection's part of the 2 s goal.
add_executable(bench_surface_selection bench_surface_selection.cpp)
target_compile_definitions(bench_surface_selection PRIVATE
  GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRASPKIT_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/../shared/objects")
target_link_libraries(bench_surface_selection PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_test(NAME bench.surface_selection_smoke COMMAND bench_surface_selection --benchmark_min_time=0.001
         --benchmark_filter=-BM_SelectOnSurface|BM_TupleTests)

# The spatial palm search (docs/spatial.md, "Reaching"): the whole plan of
# configs/spatial_auto.yaml on the box, the mug and the mustard bottle, the palm search alone against
# palm-down only, and the hand collision test (full report against first_hit). The smoke run takes
# the search alone on the box (~1 s).
add_executable(bench_spatial_palm bench_spatial_palm.cpp)
target_compile_definitions(bench_spatial_palm PRIVATE
  GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRASPKIT_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/../shared/objects")
target_link_libraries(bench_spatial_palm PRIVATE graspkit::core benchmark::benchmark graspkit_warnings)
add_dependencies(bench_spatial_palm graspkit_ik_analytic graspkit_surface_sampler graspkit_min_force
                 graspkit_ferrari_canny graspkit_spatial_max_psi graspkit_spatial_margin)
add_test(NAME bench.spatial_palm_smoke COMMAND bench_spatial_palm --benchmark_min_time=0.001
         --benchmark_filter=BM_SpatialPalmSearch/1)
