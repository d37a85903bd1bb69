graspkit_add_gtest(paper_config_test SOURCES paper_config_test.cpp LIBS graspkit::core)
add_dependencies(paper_config_test graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon graspkit_contact_margin
                 graspkit_exact_max_psi graspkit_ik_analytic)
