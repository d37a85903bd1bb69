# NLopt 2.7 (libnlopt-cxx-dev): its CMake config sets NLOPT_LIBRARIES (an imported target).
find_package(NLopt 2.7 CONFIG REQUIRED)
graspkit_add_plugin(graspkit_nlopt_max_psi
  SOURCES nlopt_max_psi.cpp nlopt_model.cpp
  LIBRARIES graspkit::core ${NLOPT_LIBRARIES})
