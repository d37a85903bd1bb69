# The simulator (core/simulation) and the host side of execution (core/execution/src/execution.cpp).
# Through libgraspkit, which holds the simulation, kinematics and execution objects.
graspkit_add_gtest(simulation_physics_test
  SOURCES mass_properties_test.cpp contact_geometry_test.cpp dynamics_test.cpp
  LIBS graspkit::core)
graspkit_add_gtest(simulation_grasp_test SOURCES paper_grasp_test.cpp LIBS graspkit::core)
graspkit_add_gtest(execution_host_test SOURCES execution_test.cpp LIBS graspkit::core)
add_dependencies(simulation_grasp_test graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic)
add_dependencies(simulation_physics_test graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic)
