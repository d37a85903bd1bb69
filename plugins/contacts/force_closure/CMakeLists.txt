graspkit_add_plugin(graspkit_force_closure SOURCES force_closure.cpp LIBRARIES graspkit::core)
