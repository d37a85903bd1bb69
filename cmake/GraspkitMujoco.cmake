# The optional MuJoCo dependency (the `mujoco` actuator, issue 15): Debian's libmujoco-dev 2.2.2
# ships a CMake config (no pkg-config file). Sets GRASPKIT_HAVE_MUJOCO.
#
# Two packaging quirks of 2.2.2 (shared/design/mujoco.md): its config calls
# find_dependency(OpenGL) (libgl-dev, libopengl-dev: scripts/setup installs them), and its
# target's interface include directories list /usr/include/libqhull_r/, which exists only with
# libqhull-dev; a missing directory there fails CMake's generate step, so the entry is dropped
# when the directory is absent (MuJoCo's public headers do not include qhull).
option(GRASPKIT_WITH_MUJOCO "Build the mujoco actuator when MuJoCo is found" ON)
set(GRASPKIT_HAVE_MUJOCO OFF)
if(GRASPKIT_WITH_MUJOCO)
  find_package(mujoco 2.2 CONFIG QUIET)
  if(mujoco_FOUND AND TARGET mujoco::mujoco)
    get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
    set(_mujoco_kept "")
    foreach(_dir IN LISTS _mujoco_includes)
      if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
        list(APPEND _mujoco_kept "${_dir}")
      endif()
    endforeach()
    set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_kept}")
    set(GRASPKIT_HAVE_MUJOCO ON)
    message(STATUS "MuJoCo ${mujoco_VERSION}: building the mujoco actuator")
  else()
    message(STATUS "MuJoCo not found: no mujoco actuator (install libmujoco-dev)")
  endif()
endif()
