include(CMakePackageConfigHelpers)

# The plugin SDK: the headers of libgraspkit's mechanics, geometry, kinematics and the planner
# building blocks, none of which names a third-party type other than Eigen's. graspkit::mechanics
# is libgraspkit with these headers; its version is its own (sdk_version.hpp.in).
set(GRASPKIT_SDK_VERSION_MAJOR 1)
set(GRASPKIT_SDK_VERSION_MINOR 0)
set(GRASPKIT_SDK_PARTS mechanics geometry kinematics planning)
set(sdk_include "${PROJECT_BINARY_DIR}/sdk/include")
configure_file(cmake/sdk_version.hpp.in "${sdk_include}/graspkit/sdk_version.hpp" @ONLY)
add_library(graspkit_sdk INTERFACE)
add_library(graspkit::mechanics ALIAS graspkit_sdk)
set_target_properties(graspkit_sdk PROPERTIES EXPORT_NAME mechanics)
target_link_libraries(graspkit_sdk INTERFACE graspkit_core)
target_include_directories(graspkit_sdk INTERFACE $<BUILD_INTERFACE:${sdk_include}>)
foreach(part IN LISTS GRASPKIT_SDK_PARTS)
  install(DIRECTORY core/${part}/include/graspkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES "${sdk_include}/graspkit/sdk_version.hpp"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspkit)

install(TARGETS graspkit_interfaces graspkit_core graspkit_sdk graspkit_app
        EXPORT graspkitTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY interfaces/graspkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
              FILES_MATCHING PATTERN "*.hpp")
install(EXPORT graspkitTargets NAMESPACE graspkit::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit)

# What the package tells out-of-tree plugins: where the installed graspkit looks for plugins,
# whether it was built with NDEBUG (the build tag's build type), and its warning set.
graspkit_flags_define_ndebug(GRASPKIT_BUILT_WITH_NDEBUG)
configure_package_config_file(cmake/graspkitConfig.cmake.in
  "${PROJECT_BINARY_DIR}/graspkitConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit
  PATH_VARS GRASPKIT_PLUGIN_SUBDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/graspkitConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/graspkitConfig.cmake"
              "${PROJECT_BINARY_DIR}/graspkitConfigVersion.cmake"
              cmake/GraspkitPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit)

# `graspkit run` needs the command, its libraries and the installed plugins with their
# manifests; scripts/run builds this target only, so a first run does not wait for the tests
# and benchmarks.
get_property(graspkit_installed_plugins GLOBAL PROPERTY GRASPKIT_INSTALLED_PLUGINS)
add_custom_target(graspkit_runtime)
add_dependencies(graspkit_runtime graspkit_app ${graspkit_installed_plugins})
