graspkit_add_gtest(result_checks_test SOURCES result_checks_test.cpp LIBS graspkit::core)
