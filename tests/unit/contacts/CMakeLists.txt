# Contact selection and the extra grasp indices (issue 6): mechanics, then the plugins through
# the pipeline. Small sample counts: each test stays well under 3 s under ASan.
graspkit_add_gtest(contacts_mechanics_test
  SOURCES force_closure_test.cpp epsilon_test.cpp candidates_box_test.cpp
  LIBS graspkit_mechanics)
graspkit_add_gtest(contacts_epsilon_spatial_test
  SOURCES epsilon_spatial_test.cpp
  LIBS graspkit_mechanics)
graspkit_add_gtest(contacts_pose_error_test
  SOURCES pose_error_contact_test.cpp
  LIBS graspkit_mechanics)
graspkit_add_gtest(contacts_selection_test
  SOURCES selection_test.cpp index_plugins_test.cpp contact_ranking_test.cpp
  LIBS graspkit::core)
add_dependencies(contacts_selection_test graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic graspkit_force_closure
                 graspkit_box_model graspkit_monte_carlo_contact graspkit_ferrari_canny)
graspkit_add_gtest(contacts_index_spatial_test
  SOURCES index_plugins_spatial_test.cpp
  LIBS graspkit::core)
add_dependencies(contacts_index_spatial_test graspkit_monte_carlo_contact graspkit_ferrari_canny)
