cmake_minimum_required(VERSION 3.25)
project(graspkit VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Grasp planning and execution for multi-fingered hands with soft fingertips")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Plugins are MODULEs with hidden visibility: only the entry point is exported.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
option(GRASPKIT_BUILD_TESTS "Build the test suite" ON)
option(GRASPKIT_BUILD_BENCHMARKS "Build the benchmarks" ON)
# libgraspkit, the view library and the graspkit command compile as unity batches of 8 sources:
# their files share heavy headers (nlohmann/json, yaml-cpp, spdlog, Eigen), whose templates a
# batch instantiates and optimises once instead of once per file. That is where the asan
# preset's build time went (docs/development.md, "Build time"). OFF for one file per TU.
option(GRASPKIT_UNITY_BUILD "Build the core library and the app as unity batches" ON)
set(GRASPKIT_UNITY_BATCH_SIZE 8)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(yaml-cpp 0.7 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(spdlog 1.10 REQUIRED CONFIG)
find_package(fmt 9 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(assimp 5.2 REQUIRED CONFIG)
find_package(fcl 0.7 REQUIRED CONFIG)
find_package(Qhull CONFIG REQUIRED)  # Qhull::qhull_r: the 6-D wrench hull (epsilon_spatial.cpp)
find_path(CDD_INCLUDE_DIR cdd/cdd.h REQUIRED)
find_library(CDD_LIBRARY cdd REQUIRED)

# Where plugins go, mirrored by the install tree so that one relative rule finds them in both.
set(GRASPKIT_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/graspkit/plugins")
set(GRASPKIT_BUILD_PLUGIN_DIR "${PROJECT_BINARY_DIR}/${GRASPKIT_PLUGIN_SUBDIR}")
set(GRASPKIT_INSTALL_PLUGIN_DIR "${CMAKE_INSTALL_FULL_LIBDIR}/graspkit/plugins")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GraspkitWarnings)
include(GraspkitPlugin)
include(GraspkitMujoco)

# The fuzz preset builds the libFuzzer targets and the sources they exercise, nothing else.
option(GRASPKIT_FUZZ "Build only the libFuzzer targets (tests/fuzz; the fuzz preset)" OFF)
if(GRASPKIT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(interfaces)
add_subdirectory(core)
add_subdirectory(drivers/herkulex)
add_subdirectory(apps/graspkit)
add_subdirectory(plugins)

if(GRASPKIT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(GraspkitTesting)
  add_subdirectory(tests)
endif()

include(GraspkitInstall)
