include(CMakePackageConfigHelpers)

install(TARGETS graspkit_interfaces graspkit_core graspkit_app
        EXPORT graspkitTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY interfaces/graspkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
              FILES_MATCHING PATTERN "*.hpp")
install(EXPORT graspkitTargets NAMESPACE graspkit::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit)
configure_package_config_file(cmake/graspkitConfig.cmake.in
  "${PROJECT_BINARY_DIR}/graspkitConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/graspkitConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/graspkitConfig.cmake"
              "${PROJECT_BINARY_DIR}/graspkitConfigVersion.cmake"
              cmake/GraspkitPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit)
