# The OMPL benchmark log writer used by `graspkit compare`, against a parser of the documented
# grammar that lives in the test.
graspkit_add_gtest(ompl_log_test
  SOURCES ompl_log_test.cpp
  LIBS graspkit::core)

# graspkit compare's library side (issue 9) on tests/fixtures/configs/compare_tiny.yaml.
# With comparison_trust_test.cpp (issue 17): plugin folders, switched stages, common subsets, units;
# comparison_mesh_test.cpp (issue 19): problems given as meshes with masses, success counts.
graspkit_add_gtest(comparison_test
  SOURCES comparison_test.cpp comparison_trust_test.cpp comparison_mesh_test.cpp
  LIBS graspkit::core)
target_compile_definitions(comparison_test PRIVATE
  GRASPKIT_FIXTURE_PLUGIN_DIR="${GRASPKIT_FIXTURE_PLUGIN_DIR}")
add_dependencies(comparison_test graspkit_fixture_good graspkit_fixed graspkit_pinv_polygon graspkit_exact_max_psi
                 graspkit_contact_margin graspkit_ferrari_canny graspkit_monte_carlo_contact
                 graspkit_ik_analytic graspkit_actuator_sim)
