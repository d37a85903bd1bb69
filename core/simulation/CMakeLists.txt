# Soft-fingertip grasp dynamics for the `sim` actuator (issue 7): mass properties, the object as a
# 6-DOF rigid body, position servos, Arimoto's contact law with stick-slip friction, sphere-object
# contact geometry and the scenario (hold, lift) with its record. An OBJECT library folded into
# libgraspkit like graspkit_mechanics, so the plugin stays thin and the unit tests link the same
# objects directly.
add_library(graspkit_simulation OBJECT
  src/mass_properties.cpp
  src/rigid_body.cpp
  src/servo.cpp
  src/mesh_nearest.cpp
  src/contact_geometry.cpp
  src/soft_contact.cpp
  src/grasp_world.cpp
  src/scenario.cpp
  src/joint_torque.cpp
  src/sim_record.cpp
  src/sim_setup.cpp
  src/sim_params.cpp
  src/sim_report.cpp)
# The objects land in libgraspkit, whose API is exported whole; visibility is decided when the
# objects are compiled, so a hidden preset at the top level must not apply here.
set_target_properties(graspkit_simulation PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET default
  VISIBILITY_INLINES_HIDDEN OFF)
target_compile_features(graspkit_simulation PUBLIC cxx_std_20)
target_include_directories(graspkit_simulation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# Forward kinematics comes from core/kinematics, the box tree (mesh contacts) and the convex hull
# (support points) from core/geometry, the torsion lever (soft contacts' torsional friction) from
# core/mechanics, and the value types from the interfaces.
target_include_directories(graspkit_simulation PRIVATE
  $<TARGET_PROPERTY:graspkit_kinematics,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:graspkit_mechanics,INTERFACE_INCLUDE_DIRECTORIES>
  $<TARGET_PROPERTY:graspkit_geometry,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(graspkit_simulation PUBLIC Eigen3::Eigen graspkit::interfaces fmt::fmt)
if(TARGET graspkit_warnings)
  target_link_libraries(graspkit_simulation PRIVATE graspkit_warnings)
endif()
