# Hand kinematics: the hand loader (hand YAML + URDF through urdfdom -> graspkit::HandModel),
# forward kinematics and position Jacobians. An OBJECT library folded into libgraspkit like
# graspkit_mechanics; the unit tests link the same objects directly.
#
# urdfdom 3.0 has no usable targets: its config sets urdfdom_INCLUDE_DIRS and
# urdfdom_LIBRARIES (the four urdfdom libraries by path, plus console_bridge::console_bridge).
# GLOBAL makes console_bridge's imported target visible to libgraspkit (core/), which links
# these libraries too: $<TARGET_OBJECTS:...> carries objects, not link dependencies.
find_package(urdfdom CONFIG REQUIRED GLOBAL)
set(GRASPKIT_KINEMATICS_LIBRARIES ${urdfdom_LIBRARIES} PARENT_SCOPE)

add_library(graspkit_kinematics OBJECT
  src/bounded_yaml.cpp
  src/forward.cpp
  src/reach_shell.cpp
  src/hand_loader.cpp)
# The objects land in libgraspkit, whose API is exported whole; visibility is decided when the
# objects are compiled, so a hidden preset at the top level must not apply here.
set_target_properties(graspkit_kinematics PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET default
  VISIBILITY_INLINES_HIDDEN OFF)
target_compile_features(graspkit_kinematics PUBLIC cxx_std_20)
target_include_directories(graspkit_kinematics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# urdfdom and console_bridge headers are needed by hand_loader.cpp only; no public header
# includes them. Linked PUBLIC-ly because an OBJECT library hands its link dependencies to
# whoever consumes the objects (the unit tests).
target_include_directories(graspkit_kinematics PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(graspkit_kinematics PUBLIC Eigen3::Eigen graspkit::interfaces yaml-cpp
                      ${urdfdom_LIBRARIES})
if(TARGET graspkit_warnings)
  target_link_libraries(graspkit_kinematics PRIVATE graspkit_warnings)
endif()
