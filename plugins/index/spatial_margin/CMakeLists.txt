graspkit_add_plugin(graspkit_spatial_margin SOURCES spatial_margin.cpp LIBRARIES graspkit::core)
