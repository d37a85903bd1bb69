# The host's checks of what stage plugins return (core/pipeline result_checks.hpp): the checks on
# hand-made results, and the pipeline with fixture plugins that break each rule.
graspkit_add_gtest(result_checks_test SOURCES result_checks_test.cpp LIBS graspkit::core)
graspkit_add_gtest(contract_plugins_test SOURCES contract_plugins_test.cpp LIBS graspkit::core)
target_compile_definitions(contract_plugins_test PRIVATE
  GRASPKIT_FIXTURE_CONTRACT_DIR="${GRASPKIT_FIXTURE_CONTRACT_DIR}")
add_dependencies(contract_plugins_test graspkit_fixture_plugins graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic graspkit_actuator_sim
                 graspkit_force_closure)
