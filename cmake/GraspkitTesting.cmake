# graspkit_add_gtest(<name> SOURCES <src>... [LIBS <lib>...])
# One small executable per test area, so that two cores build them in parallel.
function(graspkit_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest_main GTest::gmock graspkit_warnings)
  target_compile_definitions(${name} PRIVATE
    GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRASPKIT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    GRASPKIT_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/../shared/objects")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=")
endfunction()
