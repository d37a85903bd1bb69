graspkit_add_plugin(graspkit_exact_max_psi SOURCES exact_max_psi.cpp LIBRARIES graspkit::core)
