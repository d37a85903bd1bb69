add_subdirectory(view)
add_executable(graspkit_app
  main.cpp
  exit_codes.cpp
  plan_command.cpp
  plugins_command.cpp
  run_command.cpp
  servo_command.cpp
  compare_command.cpp
  view_command.cpp
  results_dir.cpp)
set_target_properties(graspkit_app PROPERTIES OUTPUT_NAME graspkit EXPORT_NAME graspkit
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}"
  UNITY_BUILD ${GRASPKIT_UNITY_BUILD}
  UNITY_BUILD_BATCH_SIZE ${GRASPKIT_UNITY_BATCH_SIZE})
target_link_libraries(graspkit_app PRIVATE graspkit::core graspkit_view graspkit::herkulex CLI11::CLI11 spdlog::spdlog fmt::fmt
                                           graspkit_warnings)
