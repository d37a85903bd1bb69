graspkit_add_plugin(graspkit_contact_margin SOURCES contact_margin.cpp LIBRARIES graspkit::core)
