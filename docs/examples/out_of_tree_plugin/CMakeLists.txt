# An out-of-tree graspkit plugin: built against an installed graspkit, loaded by the installed
# `graspkit` through GRASPKIT_PLUGIN_PATH. See docs/writing-plugins.md.
cmake_minimum_required(VERSION 3.25)
project(uniform_forces_plugin LANGUAGES CXX)

find_package(graspkit 0.1 REQUIRED CONFIG)

# graspkit_add_plugin builds a MODULE with hidden visibility, links graspkit::interfaces and
# writes the manifest beside the library after each build.
graspkit_add_plugin(uniform_forces SOURCES uniform_forces.cpp
                    OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins")
