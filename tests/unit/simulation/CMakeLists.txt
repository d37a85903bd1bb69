# The simulator (core/simulation) and the host side of execution (core/execution/src/execution.cpp).
# Through libgraspkit, which holds the simulation, kinematics and execution objects.
graspkit_add_gtest(simulation_physics_test
  SOURCES mass_properties_test.cpp contact_geometry_test.cpp dynamics_test.cpp torsion_test.cpp
  LIBS graspkit::core)
graspkit_add_gtest(simulation_grasp_test
  SOURCES paper_grasp_test.cpp spatial_execution_test.cpp closing_test.cpp
  LIBS graspkit::core)
graspkit_add_gtest(execution_host_test SOURCES execution_test.cpp LIBS graspkit::core)
add_dependencies(simulation_grasp_test graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic
                 # spatial_execution_test: configs/spatial_auto.yaml's stages
                 graspkit_surface_sampler graspkit_min_force graspkit_ferrari_canny
                 graspkit_spatial_max_psi graspkit_spatial_margin)
add_dependencies(simulation_physics_test graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic)
