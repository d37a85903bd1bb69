graspkit_add_gtest(exact_max_psi_test SOURCES exact_max_psi_test.cpp LIBS graspkit::core)
graspkit_add_gtest(max_psi_solvers_test SOURCES ipopt_nlopt_test.cpp LIBS graspkit::core)
# The plugins it loads (from the build tree), and the paper config's contact and index stages.
add_dependencies(max_psi_solvers_test graspkit_actuator_sim graspkit_ipopt_max_psi graspkit_nlopt_max_psi graspkit_fixed
                 graspkit_contact_margin)
graspkit_add_gtest(planner_comparison_test SOURCES planner_comparison_test.cpp LIBS graspkit::core)
add_dependencies(planner_comparison_test graspkit_actuator_sim graspkit_pinv_polygon graspkit_exact_max_psi
                 graspkit_ipopt_max_psi graspkit_nlopt_max_psi)
