# The plugin contract. A small shared library: the interfaces' destructors and the lifecycle
# wrappers are defined out of line here, so every plugin and the host share one vtable and one
# typeinfo per interface.
add_library(graspkit_interfaces SHARED
  src/interfaces.cpp
  src/params.cpp
  src/actuator.cpp
  src/types.cpp)
add_library(graspkit::interfaces ALIAS graspkit_interfaces)
set_target_properties(graspkit_interfaces PROPERTIES
  OUTPUT_NAME graspkit_interfaces
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME interfaces
  INSTALL_RPATH "$ORIGIN")
target_include_directories(graspkit_interfaces PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(graspkit_interfaces PUBLIC Eigen3::Eigen PRIVATE graspkit_warnings)
target_compile_features(graspkit_interfaces PUBLIC cxx_std_20)
target_compile_definitions(graspkit_interfaces PRIVATE GRASPKIT_BUILDING_INTERFACES)
