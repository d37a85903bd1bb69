# graspkit_add_plugin(<target> SOURCES <src>... [LIBRARIES <lib>...] [OUTPUT_DIRECTORY <dir>]
#                     [NO_MANIFEST] [NO_WARNINGS])
#
# Builds a plugin MODULE (hidden visibility, no "lib" prefix) and, after each build, writes the
# manifest beside it by asking `graspkit plugins manifest` to read the library's own table. The
# manifest is generated rather than hand-written so that it cannot drift from the code; the loader
# still checks that the two agree, which catches a stale manifest left behind by an old build.
# Installed with the graspkit package, so out-of-tree plugins use the same function.
#
# Warnings: the plugin gets graspkit's own warning set (-Wall -Wextra -Wpedantic, no -Werror out
# of tree). NO_WARNINGS, or GRASPKIT_PLUGIN_NO_WARNINGS=ON for every plugin of a project, opts out.

# True when the flags of the current single-config build define NDEBUG (the build tag's
# "ndebug"). Multi-config generators decide per configuration: the loader's check covers them.
function(graspkit_flags_define_ndebug out)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
  set(flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}")
  if(flags MATCHES "(^| )[-/]DNDEBUG($| |=)")
    set(${out} ON PARENT_SCOPE)
  else()
    set(${out} OFF PARENT_SCOPE)
  endif()
endfunction()

function(graspkit_add_plugin target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_MANIFEST;NO_WARNINGS" "OUTPUT_DIRECTORY"
                        "SOURCES;LIBRARIES")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "graspkit_add_plugin(${target}): SOURCES is required")
  endif()
  # Out of tree: a plugin compiled with and without NDEBUG against graspkit has another build
  # tag, and the loader would refuse it at run time. Say so now, with the fix.
  if(NOT TARGET graspkit_app AND DEFINED GRASPKIT_BUILT_WITH_NDEBUG AND NOT CMAKE_CONFIGURATION_TYPES)
    graspkit_flags_define_ndebug(plugin_ndebug)
    if(GRASPKIT_BUILT_WITH_NDEBUG AND NOT plugin_ndebug)
      message(FATAL_ERROR
        "graspkit_add_plugin(${target}): CMAKE_BUILD_TYPE '${CMAKE_BUILD_TYPE}' does not define "
        "NDEBUG, but graspkit was built with NDEBUG: graspkit would refuse to load the plugin "
        "(build tag 'debug' vs 'ndebug'). Define NDEBUG (e.g. -DCMAKE_CXX_FLAGS_DEBUG=\"-g -O0 "
        "-DNDEBUG\" for a debuggable build) or build RelWithDebInfo/Release, or build graspkit "
        "in Debug.")
    elseif(NOT GRASPKIT_BUILT_WITH_NDEBUG AND plugin_ndebug)
      message(FATAL_ERROR
        "graspkit_add_plugin(${target}): CMAKE_BUILD_TYPE '${CMAKE_BUILD_TYPE}' defines NDEBUG, "
        "but graspkit was built without it: graspkit would refuse to load the plugin (build tag "
        "'ndebug' vs 'debug'). Build the plugin in Debug too, or use a graspkit built "
        "RelWithDebInfo/Release.")
    endif()
  endif()
  # graspkit's own plugins (no OUTPUT_DIRECTORY, inside the graspkit build) go to the shared
  # plugin folder and are installed; anything else stays where it is told.
  set(install_it OFF)
  if(NOT arg_OUTPUT_DIRECTORY)
    if(DEFINED GRASPKIT_BUILD_PLUGIN_DIR AND TARGET graspkit_app)
      set(arg_OUTPUT_DIRECTORY "${GRASPKIT_BUILD_PLUGIN_DIR}")
      set(install_it ON)
    else()
      set(arg_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    endif()
  endif()
  add_library(${target} MODULE ${arg_SOURCES})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    # Installed in <prefix>/lib/graspkit/plugins, beside <prefix>/lib/libgraspkit*.so
    INSTALL_RPATH "$ORIGIN/../.."
    LIBRARY_OUTPUT_DIRECTORY "${arg_OUTPUT_DIRECTORY}")
  if(TARGET graspkit::interfaces)
    target_link_libraries(${target} PRIVATE graspkit::interfaces)
  endif()
  if(NOT arg_NO_WARNINGS AND NOT GRASPKIT_PLUGIN_NO_WARNINGS)
    if(TARGET graspkit_warnings)
      target_link_libraries(${target} PRIVATE graspkit_warnings)
    elseif(GRASPKIT_PLUGIN_WARNING_FLAGS)
      target_compile_options(${target} PRIVATE ${GRASPKIT_PLUGIN_WARNING_FLAGS})
    endif()
  endif()
  if(arg_LIBRARIES)
    target_link_libraries(${target} PRIVATE ${arg_LIBRARIES})
  endif()
  if(NOT arg_NO_MANIFEST)
    if(TARGET graspkit_app)
      set(tool graspkit_app)
    else()
      set(tool graspkit::graspkit)
    endif()
    add_custom_command(TARGET ${target} POST_BUILD
      COMMAND $<TARGET_FILE:${tool}> plugins manifest $<TARGET_FILE:${target}>
              --output "${arg_OUTPUT_DIRECTORY}/${target}.plugin.yaml"
      COMMENT "Writing manifest ${target}.plugin.yaml"
      VERBATIM)
    if(TARGET graspkit_app)
      add_dependencies(${target} graspkit_app)
    endif()
  endif()
  if(install_it)
    # What `graspkit run` needs: the graspkit_runtime target (GraspkitInstall.cmake) builds these.
    set_property(GLOBAL APPEND PROPERTY GRASPKIT_INSTALLED_PLUGINS ${target})
    install(TARGETS ${target} LIBRARY DESTINATION "${GRASPKIT_PLUGIN_SUBDIR}")
    if(NOT arg_NO_MANIFEST)
      install(FILES "${arg_OUTPUT_DIRECTORY}/${target}.plugin.yaml"
              DESTINATION "${GRASPKIT_PLUGIN_SUBDIR}")
    endif()
  endif()
endfunction()
