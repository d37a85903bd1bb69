# Object geometry: mesh import (assimp), checks, slicing into planar contours, and sphere/capsule
# distances (FCL). An OBJECT library folded into libgraspkit like graspkit_mechanics; the unit
# tests link the same objects directly.
# assimp and fcl are found at the top level, so that libgraspkit can link them too.
add_library(graspkit_geometry OBJECT
  src/mesh_io.cpp
  src/assimp_read.cpp
  src/assimp_read_child.cpp
  src/assimp_read_cache.cpp
  src/child_process.cpp
  src/ply_list_check.cpp
  src/mesh_check.cpp
  src/slice.cpp
  src/polygon.cpp
  src/collision.cpp
  src/box_tree.cpp
  src/sphere_reach.cpp
  src/spatial_pose_error.cpp
  src/surface_sampling.cpp)
# The objects land in libgraspkit, whose API is exported whole; visibility is decided when the
# objects are compiled, so a hidden preset at the top level must not apply here.
set_target_properties(graspkit_geometry PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET default
  VISIBILITY_INLINES_HIDDEN OFF)
target_compile_features(graspkit_geometry PUBLIC cxx_std_20)
target_include_directories(graspkit_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# assimp and FCL are implementation details: only assimp_read.cpp and collision.cpp include their
# headers, and no public header does. But an OBJECT library hands its link dependencies to
# whoever consumes the objects, so they are linked PUBLIC-ly (their include directories come
# along; harmless, the public headers do not use them).
target_link_libraries(graspkit_geometry PUBLIC Eigen3::Eigen assimp::assimp fcl)
if(TARGET graspkit_warnings)
  target_link_libraries(graspkit_geometry PRIVATE graspkit_warnings)
endif()
