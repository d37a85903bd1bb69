graspkit_add_gtest(config_load_test SOURCES config_load_test.cpp LIBS graspkit::core)
graspkit_add_gtest(param_binding_test SOURCES param_binding_test.cpp LIBS graspkit::core)
graspkit_add_gtest(mesh_object_test SOURCES mesh_object_test.cpp LIBS graspkit::core)
graspkit_add_gtest(pipeline_config_test SOURCES pipeline_config_test.cpp LIBS graspkit::core)
target_compile_definitions(pipeline_config_test PRIVATE
  GRASPKIT_FIXTURE_PLUGIN_DIR="${GRASPKIT_FIXTURE_PLUGIN_DIR}")
add_dependencies(pipeline_config_test graspkit_fixture_plugins graspkit_fixed)
graspkit_add_gtest(hostile_config_test SOURCES hostile_config_test.cpp LIBS graspkit::core)
graspkit_add_gtest(atomic_file_test SOURCES atomic_file_test.cpp LIBS graspkit::core)
