graspkit_add_gtest(exact_max_psi_test SOURCES exact_max_psi_test.cpp LIBS graspkit::core)
