graspkit_add_plugin(graspkit_pinv_polygon SOURCES pinv_polygon.cpp LIBRARIES graspkit::core)
