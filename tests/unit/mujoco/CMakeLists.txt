# The mujoco actuator's world (plugins/actuator/mujoco), linked directly; one translation unit
# (compile time). Built only with MuJoCo found; without it tests/CMakeLists.txt reports the
# mujoco tests as skipped by name.
graspkit_add_gtest(mujoco_test SOURCES mujoco_test.cpp LIBS graspkit_mujoco_world)
target_include_directories(mujoco_test PRIVATE ${PROJECT_SOURCE_DIR}/plugins/actuator/mujoco)
add_dependencies(mujoco_test graspkit_actuator_sim graspkit_fixed graspkit_pinv_polygon
                 graspkit_contact_margin graspkit_ik_analytic)
