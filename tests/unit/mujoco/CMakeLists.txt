# The mujoco actuator's world (plugins/actuator/mujoco), linked directly. Built only with MuJoCo
# found; without it tests/CMakeLists.txt reports these names as skipped.
graspkit_add_gtest(mujoco_contact_test SOURCES contact_law_test.cpp LIBS graspkit_mujoco_world)
graspkit_add_gtest(mujoco_grasp_test SOURCES grasp_test.cpp LIBS graspkit_mujoco_world)
foreach(t mujoco_contact_test mujoco_grasp_test)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/plugins/actuator/mujoco)
endforeach()
add_dependencies(mujoco_grasp_test graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic)
