# Contact mechanics and the paper's force planner (Baba et al., Sec. 4-5): pure computation on
# fixed-size Eigen types, no I/O. An OBJECT library so that the top level can fold it into
# libgraspkit while the unit tests link the same objects directly.
add_library(graspkit_mechanics OBJECT
  src/soft_fingertip.cpp
  src/planar_contacts.cpp
  src/equilibrium.cpp
  src/cone_exact.cpp
  src/cone_cdd.cpp
  src/cone_diagnosis.cpp
  src/pinv_polygon.cpp
  src/fingertip_targets.cpp
  src/contact_margin.cpp
  src/max_psi_problem.cpp
  src/max_psi_exact.cpp
  src/force_closure.cpp
  src/epsilon_cdd.cpp
  src/cdd_session.cpp
  src/edge_candidates.cpp
  src/box_model.cpp
  src/pose_error_contact.cpp
  src/random_grasp.cpp
  src/spatial_contacts.cpp
  src/spatial_margin.cpp
  src/spatial_forces.cpp
  src/spatial_torsion_loop.cpp
  src/random_spatial_grasp.cpp
  src/epsilon_spatial.cpp
  src/epsilon_expanding.cpp
  src/spatial_closure.cpp)
# The objects land in libgraspkit, whose API is exported whole; visibility is decided when the
# objects are compiled, so a hidden preset at the top level must not apply here.
set_target_properties(graspkit_mechanics PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET default
  VISIBILITY_INLINES_HIDDEN OFF)
target_compile_features(graspkit_mechanics PUBLIC cxx_std_20)
target_include_directories(graspkit_mechanics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# cddlib is an implementation detail (only cone_cdd.cpp and epsilon_cdd.cpp see its headers), but an OBJECT library
# hands its link dependencies to whoever consumes the objects, so it is linked PUBLIC-ly below.
target_include_directories(graspkit_mechanics PRIVATE ${CDD_INCLUDE_DIR})
target_link_libraries(graspkit_mechanics PUBLIC Eigen3::Eigen ${CDD_LIBRARY})
# qhull (reentrant C library) likewise: only epsilon_spatial.cpp includes it.
target_link_libraries(graspkit_mechanics PUBLIC Qhull::qhull_r)
if(TARGET graspkit_warnings)
  target_link_libraries(graspkit_mechanics PRIVATE graspkit_warnings)
endif()
