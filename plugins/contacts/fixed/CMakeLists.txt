graspkit_add_plugin(graspkit_fixed SOURCES fixed_contacts.cpp LIBRARIES graspkit::core)
