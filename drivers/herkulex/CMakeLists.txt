# libgraspkit_herkulex: the HerkuleX servo protocol (codec, stream parser), the serial port and
# bus, the joint <-> servo mapping, and the bus emulator on a pseudo-terminal. Used by the
# `herkulex` actuator plugin, the `graspkit servo` command, the tests and the benchmark.
add_library(graspkit_herkulex SHARED
  src/protocol.cpp
  src/codec.cpp
  src/stream_parser.cpp
  src/transport.cpp
  src/serial_port.cpp
  src/custom_baud.cpp
  src/bus.cpp
  src/servo_map.cpp
  src/emulator.cpp
  src/torque_off_guard.cpp)
add_library(graspkit::herkulex ALIAS graspkit_herkulex)
set_target_properties(graspkit_herkulex PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  # A C++ API used by the plugin, the app and the tests: export it whole, like libgraspkit.
  CXX_VISIBILITY_PRESET default
  VISIBILITY_INLINES_HIDDEN OFF
  INSTALL_RPATH "$ORIGIN")
target_include_directories(graspkit_herkulex PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(graspkit_herkulex PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
# openpty lives in libutil (folded into libc from glibc 2.34; Debian 12 still ships libutil).
target_link_libraries(graspkit_herkulex PUBLIC Threads::Threads PRIVATE util graspkit_warnings)
install(TARGETS graspkit_herkulex LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
