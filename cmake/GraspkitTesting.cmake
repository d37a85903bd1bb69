# graspkit_add_gtest(<name> SOURCES <src>... [OPTIMIZED <src>...] [LIBS <lib>...])
# One small executable per test area, so that two cores build them in parallel.
#
# Build time (docs/development.md, "Build time"): test code is compiled with
# GRASPKIT_TEST_CXX_FLAGS appended (they come last, so they override the build type's -O and -g)
# and with one precompiled header shared by every test executable. The code under test keeps the
# build type's flags: only the tests' own sources are affected.
set(GRASPKIT_TEST_CXX_FLAGS "-O0 -g1" CACHE STRING
    "Flags appended to the test sources' compile line (after the build type's)")
# Sources listed as OPTIMIZED do heavy computing in the test itself (brute-force references, many
# IK calls through header templates) and run several times slower at -O0; they get these flags
# instead, without the precompiled header (whose -O0 they would not match).
set(GRASPKIT_TEST_OPTIMIZED_CXX_FLAGS "-O2 -g1" CACHE STRING
    "Flags appended to the compute-heavy test sources (graspkit_add_gtest OPTIMIZED)")
option(GRASPKIT_TEST_PCH "Compile the tests with one shared precompiled header" ON)
separate_arguments(_graspkit_test_flags UNIX_COMMAND "${GRASPKIT_TEST_CXX_FLAGS}")
separate_arguments(_graspkit_test_optimized_flags UNIX_COMMAND "${GRASPKIT_TEST_OPTIMIZED_CXX_FLAGS}")

if(GRASPKIT_TEST_PCH)
  add_executable(graspkit_test_pch "${PROJECT_SOURCE_DIR}/tests/support/test_pch_anchor.cpp")
  target_link_libraries(graspkit_test_pch PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json
                                                  yaml-cpp GTest::gtest GTest::gmock
                                                  graspkit_warnings)
  target_compile_options(graspkit_test_pch PRIVATE ${_graspkit_test_flags})
  target_precompile_headers(graspkit_test_pch PRIVATE
                            "${PROJECT_SOURCE_DIR}/tests/support/test_pch.hpp")
endif()

function(graspkit_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;OPTIMIZED;LIBS")
  add_executable(${name} ${arg_SOURCES} ${arg_OPTIMIZED})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} GTest::gtest_main GTest::gmock graspkit_warnings
                                        Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp)
  target_compile_options(${name} PRIVATE ${_graspkit_test_flags})
  target_compile_definitions(${name} PRIVATE
    GRASPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRASPKIT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    GRASPKIT_OBJECTS_DIR="${PROJECT_SOURCE_DIR}/../shared/objects")
  if(GRASPKIT_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM graspkit_test_pch)
  endif()
  foreach(src IN LISTS arg_OPTIMIZED)
    set_source_files_properties(${src} TARGET_DIRECTORY ${name} PROPERTIES
      COMPILE_OPTIONS "${_graspkit_test_optimized_flags}" SKIP_PRECOMPILE_HEADERS ON)
  endforeach()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GRASPKIT_PLUGIN_PATH=")
endfunction()
