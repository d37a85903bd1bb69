# graspkit_add_plugin(<target> SOURCES <src>... [LIBRARIES <lib>...] [OUTPUT_DIRECTORY <dir>]
#                     [NO_MANIFEST])
#
# Builds a plugin MODULE (hidden visibility, no "lib" prefix) and, after each build, writes the
# manifest beside it by asking `graspkit plugins manifest` to read the library's own table. The
# manifest is generated rather than hand-written so that it cannot drift from the code; the loader
# still checks that the two agree, which catches a stale manifest left behind by an old build.
# Installed with the graspkit package, so out-of-tree plugins use the same function.
function(graspkit_add_plugin target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_MANIFEST" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "graspkit_add_plugin(${target}): SOURCES is required")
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
  if(TARGET graspkit_warnings)
    target_link_libraries(${target} PRIVATE graspkit_warnings)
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
    install(TARGETS ${target} LIBRARY DESTINATION "${GRASPKIT_PLUGIN_SUBDIR}")
    if(NOT arg_NO_MANIFEST)
      install(FILES "${arg_OUTPUT_DIRECTORY}/${target}.plugin.yaml"
              DESTINATION "${GRASPKIT_PLUGIN_SUBDIR}")
    endif()
  endif()
endfunction()
