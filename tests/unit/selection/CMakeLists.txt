# Contact selection on surfaces (issue 19, surface_sampler): the sampling and the cheap tuple
# tests, then the selection itself and the YCB scans through the pipeline. Two executables so
# that two cores build them in parallel.
graspkit_add_gtest(selection_sampling_test
  SOURCES surface_sampling_test.cpp spatial_closure_test.cpp
  LIBS graspkit::core)
graspkit_add_gtest(selection_surface_test
  SOURCES surface_selection_test.cpp ycb_selection_test.cpp
  LIBS graspkit::core)
add_dependencies(selection_surface_test graspkit_surface_sampler graspkit_min_force
                 graspkit_ferrari_canny graspkit_spatial_max_psi graspkit_spatial_margin)
