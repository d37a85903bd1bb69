# Out-of-tree graspkit plugins: built against an installed graspkit, loaded by the installed
# `graspkit` through GRASPKIT_PLUGIN_PATH, or installed beside the built-in plugins.
# See docs/writing-plugins.md.
cmake_minimum_required(VERSION 3.25)
project(graspkit_example_plugins LANGUAGES CXX)

find_package(graspkit 0.1 REQUIRED CONFIG)

# graspkit_add_plugin builds a MODULE with hidden visibility and graspkit's warning flags, links
# graspkit::interfaces and writes the manifest beside the library after each build.
# uniform_forces reuses the SDK's mechanics (graspkit::mechanics, i.e. libgraspkit);
# min_normal_force needs the interfaces only.
graspkit_add_plugin(uniform_forces SOURCES uniform_forces.cpp LIBRARIES graspkit::mechanics
                    OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins")
graspkit_add_plugin(min_normal_force SOURCES min_normal_force.cpp
                    OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins")

# `cmake --install build` puts them beside the built-in plugins, where the installed graspkit
# finds them without GRASPKIT_PLUGIN_PATH.
install(TARGETS uniform_forces min_normal_force LIBRARY DESTINATION "${GRASPKIT_INSTALL_PLUGIN_DIR}")
install(FILES "${CMAKE_BINARY_DIR}/plugins/uniform_forces.plugin.yaml"
              "${CMAKE_BINARY_DIR}/plugins/min_normal_force.plugin.yaml"
        DESTINATION "${GRASPKIT_INSTALL_PLUGIN_DIR}")
