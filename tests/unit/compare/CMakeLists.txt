# The OMPL benchmark log writer used by `graspkit compare`, against a parser of the documented
# grammar that lives in the test.
graspkit_add_gtest(ompl_log_test
  SOURCES ompl_log_test.cpp
  LIBS graspkit::core)
