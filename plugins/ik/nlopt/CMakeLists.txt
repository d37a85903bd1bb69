# IkSolver `nlopt`: numerical IK per finger for any revolute chain with >= 3 joints.
# NLopt 2.7 (libnlopt-cxx-dev): its CMake config sets NLOPT_LIBRARIES (an imported target).
find_package(NLopt 2.7 CONFIG REQUIRED)
graspkit_add_plugin(graspkit_ik_nlopt SOURCES nlopt_ik.cpp LIBRARIES graspkit::core ${NLOPT_LIBRARIES})
