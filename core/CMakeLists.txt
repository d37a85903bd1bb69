# libgraspkit: config, plugin loader, pipeline, reports, and the mechanics of the paper.
configure_file(include/graspkit/core/version.hpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/include/graspkit/core/version.hpp" @ONLY)

add_subdirectory(mechanics)
add_subdirectory(geometry)
add_subdirectory(kinematics)
add_subdirectory(simulation)

add_library(graspkit_core SHARED
  src/atomic_file.cpp
  src/config.cpp
  src/did_you_mean.cpp
  src/hand_collision.cpp
  src/execution.cpp
  src/execution_report.cpp
  src/library_registry.cpp
  src/manifest.cpp
  src/palm_placement.cpp
  src/param_binding.cpp
  src/pipeline.cpp
  src/contact_ranking.cpp
  src/triple_selection.cpp
  src/surface_selection.cpp
  src/surface_candidates.cpp
  src/load_capacity.cpp
  src/max_psi_plan.cpp
  src/planar.cpp
  src/spatial_plan.cpp
  src/spatial_contact_check.cpp
  src/plan_report.cpp
  src/plugin_error.cpp
  src/plugin_loader.cpp
  src/plugin_table_check.cpp
  src/polygon_winding.cpp
  src/problem_config.cpp
  src/yaml_structure.cpp
  src/comparison_spec.cpp
  src/comparison_run.cpp
  src/comparison_stats.cpp
  src/comparison_report.cpp
  src/comparison_files.cpp
  src/comparison_ompl.cpp
  src/ompl_log.cpp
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
  INSTALL_RPATH "$ORIGIN")
target_include_directories(graspkit_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/mechanics/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/geometry/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/kinematics/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/simulation/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(graspkit_core
  PUBLIC graspkit::interfaces yaml-cpp
  PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog fmt::fmt ${CDD_LIBRARY} Qhull::qhull_r assimp::assimp fcl ${GRASPKIT_KINEMATICS_LIBRARIES}
          ${CMAKE_DL_LIBS}
          graspkit_warnings)
target_compile_definitions(graspkit_core PRIVATE
  GRASPKIT_INSTALL_PLUGIN_DIR="${GRASPKIT_INSTALL_PLUGIN_DIR}")
# The mechanics are called by plugins through libgraspkit: their symbols must be visible.
set_target_properties(graspkit_mechanics PROPERTIES
  CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF)
