graspkit_add_plugin(graspkit_ferrari_canny SOURCES ferrari_canny.cpp LIBRARIES graspkit::core)
