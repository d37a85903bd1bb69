# Hand loading, forward kinematics, and the two IK plugins (loaded from the build tree).
get_filename_component(_kinematics_repo "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
graspkit_add_gtest(kinematics_hand_test SOURCES hand_loader_test.cpp hostile_hand_test.cpp
                   LIBS graspkit_kinematics)
graspkit_add_gtest(kinematics_fk_test SOURCES forward_test.cpp LIBS graspkit_kinematics)
# The IK test uses kinematics through libgraspkit, as the plugins do (the objects are in it).
graspkit_add_gtest(kinematics_ik_test OPTIMIZED ik_test.cpp LIBS graspkit::core)  # FK in the test
add_dependencies(kinematics_ik_test graspkit_actuator_sim graspkit_ik_analytic graspkit_ik_nlopt)
graspkit_add_gtest(kinematics_palm_test SOURCES palm_placement_test.cpp LIBS graspkit::core)
add_dependencies(kinematics_palm_test graspkit_ik_analytic graspkit_ik_nlopt graspkit_fixed
                 graspkit_pinv_polygon graspkit_contact_margin graspkit_actuator_sim)
# The spatial palm search (any side, any finger assignment), its reach shell, and
# configs/spatial_auto.yaml.
graspkit_add_gtest(kinematics_spatial_palm_test SOURCES spatial_palm_test.cpp reach_shell_test.cpp
                   LIBS graspkit::core)
add_dependencies(kinematics_spatial_palm_test graspkit_ik_analytic graspkit_surface_sampler
                 graspkit_min_force graspkit_ferrari_canny graspkit_spatial_max_psi
                 graspkit_spatial_margin)
foreach(_t kinematics_hand_test kinematics_fk_test kinematics_ik_test kinematics_palm_test
        kinematics_spatial_palm_test)
  target_compile_definitions(${_t} PRIVATE KINEMATICS_REPO_DIR="${_kinematics_repo}")
endforeach()
