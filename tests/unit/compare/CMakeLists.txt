# The OMPL benchmark log writer used by `graspkit compare`, against a parser of the documented
# grammar that lives in the test.
graspkit_add_gtest(ompl_log_test
  SOURCES ompl_log_test.cpp
  LIBS graspkit::core)

# graspkit compare's library side (issue 9) on tests/fixtures/configs/compare_tiny.yaml.
graspkit_add_gtest(comparison_test
  SOURCES comparison_test.cpp
  LIBS graspkit::core)
add_dependencies(comparison_test graspkit_fixed graspkit_pinv_polygon graspkit_exact_max_psi
                 graspkit_contact_margin graspkit_ferrari_canny graspkit_monte_carlo_contact
                 graspkit_ik_analytic graspkit_actuator_sim)
