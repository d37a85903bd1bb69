# libgraspkit: config, plugin loader, pipeline, reports, and the mechanics of the paper.
configure_file(version.hpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/include/graspkit/core/version.hpp" @ONLY)

add_subdirectory(mechanics)
add_subdirectory(geometry)
add_subdirectory(kinematics)
add_subdirectory(simulation)

# libgraspkit's own parts, one folder per job (docs/architecture.md): the plugin host, config,
# the pipeline, the building blocks planner plugins share, execution, the comparison, utilities.
set(GRASPKIT_CORE_PARTS host config pipeline planning execution comparison util)
set(GRASPKIT_CORE_SOURCES
  host/src/manifest.cpp
  host/src/param_binding.cpp
  host/src/plugin_error.cpp
  host/src/plugin_loader.cpp
  host/src/library_registry.cpp
  host/src/plugin_table_check.cpp
  config/src/config.cpp
  config/src/problem_config.cpp
  config/src/yaml_structure.cpp
  config/src/polygon_winding.cpp
  pipeline/src/pipeline.cpp
  pipeline/src/contact_ranking.cpp
  pipeline/src/palm_placement.cpp
  pipeline/src/spatial_palm_search.cpp
  pipeline/src/spatial_palm_plan.cpp
  pipeline/src/hand_collision.cpp
  pipeline/src/plan_report.cpp
  pipeline/src/spatial_contact_check.cpp
  pipeline/src/result_checks.cpp
  pipeline/src/force_plan_checks.cpp
  planning/src/max_psi_plan.cpp
  planning/src/planar.cpp
  planning/src/spatial_plan.cpp
  planning/src/triple_selection.cpp
  planning/src/surface_selection.cpp
  planning/src/surface_candidates.cpp
  planning/src/load_capacity.cpp
  execution/src/execution.cpp
  execution/src/execution_report.cpp
  comparison/src/comparison_spec.cpp
  comparison/src/comparison_run.cpp
  comparison/src/comparison_stats.cpp
  comparison/src/comparison_report.cpp
  comparison/src/comparison_files.cpp
  comparison/src/comparison_ompl.cpp
  comparison/src/ompl_log.cpp
  comparison/src/variant_overrides.cpp
  util/src/atomic_file.cpp
  util/src/did_you_mean.cpp)
add_library(graspkit_core SHARED
  ${GRASPKIT_CORE_SOURCES}
  $<TARGET_OBJECTS:graspkit_mechanics>
  $<TARGET_OBJECTS:graspkit_geometry>
  $<TARGET_OBJECTS:graspkit_kinematics>
  $<TARGET_OBJECTS:graspkit_simulation>)
add_library(graspkit::core ALIAS graspkit_core)
set_target_properties(graspkit_core PROPERTIES
  OUTPUT_NAME graspkit
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME core
  # Core's API is C++ classes used by the app, plugins and tests: export it whole.
  CXX_VISIBILITY_PRESET default
  VISIBILITY_INLINES_HIDDEN OFF
  INSTALL_RPATH "$ORIGIN"
  UNITY_BUILD ${GRASPKIT_UNITY_BUILD}
  UNITY_BUILD_BATCH_SIZE ${GRASPKIT_UNITY_BATCH_SIZE})
target_include_directories(graspkit_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/mechanics/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/geometry/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/kinematics/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/simulation/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
foreach(part IN LISTS GRASPKIT_CORE_PARTS)
  target_include_directories(graspkit_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${part}/include>)
endforeach()
# yaml-cpp is public in the build tree only: config.hpp hands out YAML nodes to the app and the
# tests, but no installed header names a yaml-cpp type, so the package does not need yaml-cpp.
target_link_libraries(graspkit_core
  PUBLIC graspkit::interfaces $<BUILD_INTERFACE:yaml-cpp>
  PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt ${CDD_LIBRARY} Qhull::qhull_r assimp::assimp fcl ${GRASPKIT_KINEMATICS_LIBRARIES}
          ${CMAKE_DL_LIBS}
          graspkit_warnings)
target_compile_definitions(graspkit_core PRIVATE
  GRASPKIT_INSTALL_PLUGIN_DIR="${GRASPKIT_INSTALL_PLUGIN_DIR}")
# The mechanics are called by plugins through libgraspkit: their symbols must be visible.
set_target_properties(graspkit_mechanics PROPERTIES
  CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF)
