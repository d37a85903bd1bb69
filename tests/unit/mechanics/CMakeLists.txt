# One executable per area, so that two cores build them in parallel.
graspkit_add_gtest(mechanics_fingertip_test
  SOURCES soft_fingertip_test.cpp fingertip_targets_test.cpp contact_margin_test.cpp
  LIBS graspkit_mechanics)
graspkit_add_gtest(mechanics_equilibrium_test
  SOURCES planar_contacts_test.cpp equilibrium_test.cpp
  LIBS graspkit_mechanics)
graspkit_add_gtest(mechanics_cone_test
  SOURCES cone_test.cpp spatial_plans_regression_test.cpp
  LIBS graspkit_mechanics)
graspkit_add_gtest(mechanics_pinv_polygon_test
  SOURCES pinv_polygon_test.cpp paper_example_test.cpp
  LIBS graspkit_mechanics)
graspkit_add_gtest(mechanics_property_test
  SOURCES pinv_polygon_property_test.cpp
  LIBS graspkit_mechanics)
