# Actuator `mujoco`: executes joint targets on the same grasp in MuJoCo (issue 15). The world is a
# static library so that tests/unit/mujoco links the same code; the plugin is a thin adapter.
add_library(graspkit_mujoco_world STATIC
  mujoco_errors.cpp
  fingertip_contact.cpp
  mjcf_model.cpp
  mujoco_world.cpp)
set_target_properties(graspkit_mujoco_world PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(graspkit_mujoco_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspkit_mujoco_world PUBLIC graspkit::core mujoco::mujoco PRIVATE fmt::fmt)
target_link_libraries(graspkit_mujoco_world PRIVATE graspkit_warnings)
graspkit_add_plugin(graspkit_actuator_mujoco SOURCES mujoco_actuator.cpp
                    LIBRARIES graspkit_mujoco_world)
