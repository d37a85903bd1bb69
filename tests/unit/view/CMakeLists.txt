# graspkit view (issue 16): the scene data the page is drawn from. The page itself is tested in a
# real browser (tests/browser/), the command in tests/integration/view_cli.sh.
graspkit_add_gtest(view_scene_test SOURCES scene_test.cpp LIBS graspkit_view)
target_compile_definitions(view_scene_test PRIVATE VIEW_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}")
