# Object geometry: one executable per area, so that two cores build them in parallel.
get_filename_component(_geometry_fixtures "${CMAKE_CURRENT_SOURCE_DIR}/../../fixtures/meshes" ABSOLUTE)
get_filename_component(_geometry_repo "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
set(_geometry_defs
  GEOMETRY_FIXTURES_DIR="${_geometry_fixtures}"
  GEOMETRY_REPO_DIR="${_geometry_repo}")
graspkit_add_gtest(geometry_mesh_test
  SOURCES mesh_io_test.cpp mesh_check_test.cpp hostile_mesh_test.cpp mesh_reader_child_test.cpp
  LIBS graspkit_geometry)
graspkit_add_gtest(geometry_slice_test
  SOURCES slice_test.cpp polygon_test.cpp
  LIBS graspkit_geometry)
graspkit_add_gtest(geometry_collision_test
  SOURCES collision_test.cpp
  LIBS graspkit_geometry)
graspkit_add_gtest(geometry_ycb_test
  SOURCES ycb_mesh_test.cpp
  LIBS graspkit_geometry)
graspkit_add_gtest(geometry_sphere_reach_test
  SOURCES spatial_pose_error_test.cpp
  OPTIMIZED sphere_reach_test.cpp  # brute force over 16k triangles: 131 s at -O0
  LIBS graspkit_geometry)
foreach(_t geometry_mesh_test geometry_slice_test geometry_collision_test geometry_ycb_test
        geometry_sphere_reach_test)
  target_compile_definitions(${_t} PRIVATE ${_geometry_defs})
endforeach()
# The child-process runner is private to the geometry library (core/geometry/src).
target_include_directories(geometry_mesh_test PRIVATE "${_geometry_repo}/core/geometry/src")
