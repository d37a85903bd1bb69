graspkit_add_plugin(graspkit_min_force SOURCES min_force.cpp LIBRARIES graspkit::core)
