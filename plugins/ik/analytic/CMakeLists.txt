# IkSolver `analytic`: closed-form IK for abduction + 2-link planar fingers (the reference hand).
graspkit_add_plugin(graspkit_ik_analytic SOURCES analytic_ik.cpp LIBRARIES graspkit::core)
