graspkit_add_plugin(graspkit_box_model SOURCES box_model.cpp LIBRARIES graspkit::core)
