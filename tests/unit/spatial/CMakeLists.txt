graspkit_add_gtest(spatial_mechanics_test SOURCES spatial_mechanics_test.cpp LIBS graspkit_mechanics)
graspkit_add_gtest(spatial_pipeline_test SOURCES spatial_pipeline_test.cpp LIBS graspkit::core)
add_dependencies(spatial_pipeline_test graspkit_fixed graspkit_spatial_max_psi graspkit_min_force
                 graspkit_spatial_margin graspkit_contact_margin graspkit_pinv_polygon
                 graspkit_exact_max_psi graspkit_ipopt_max_psi graspkit_nlopt_max_psi
                 graspkit_ik_analytic graspkit_actuator_sim)
graspkit_add_gtest(spatial_planners_test SOURCES spatial_planners_test.cpp LIBS graspkit::core)
add_dependencies(spatial_planners_test graspkit_spatial_max_psi graspkit_min_force
                 graspkit_ipopt_max_psi)
