foreach(area discovery load threads)
  graspkit_add_gtest(loader_${area}_test SOURCES loader_${area}_test.cpp LIBS graspkit::core)
  target_compile_definitions(loader_${area}_test PRIVATE
    GRASPKIT_FIXTURE_PLUGIN_DIR="${GRASPKIT_FIXTURE_PLUGIN_DIR}")
  add_dependencies(loader_${area}_test graspkit_fixture_plugins)
endforeach()

add_executable(exit_with_live_plugin exit_with_live_plugin.cpp)
target_link_libraries(exit_with_live_plugin PRIVATE graspkit::core graspkit_warnings)
add_dependencies(exit_with_live_plugin graspkit_fixture_plugins)
add_test(NAME loader.exit_with_live_plugin
         COMMAND "${PROJECT_SOURCE_DIR}/tests/support/expect.sh" 0 "^live instance: yes$" --
                 $<TARGET_FILE:exit_with_live_plugin> "${GRASPKIT_FIXTURE_PLUGIN_DIR}")

graspkit_add_gtest(plugin_table_check_test SOURCES plugin_table_check_test.cpp LIBS graspkit::core)
