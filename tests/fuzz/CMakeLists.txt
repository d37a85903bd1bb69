# libFuzzer targets (the `fuzz` preset: clang++-14, -fsanitize=fuzzer,address,undefined). Only
# the sources the targets exercise are compiled, once, into one static library: the whole of
# libgraspkit under clang and the sanitizers would cost CI minutes for code no target reaches.
# scripts/test runs each target a few seconds on its corpus; scripts/fuzz runs campaigns.
set(src "${PROJECT_SOURCE_DIR}")
find_package(urdfdom CONFIG REQUIRED)
add_library(graspkit_fuzz_code STATIC
  ${src}/interfaces/src/interfaces.cpp
  ${src}/interfaces/src/params.cpp
  ${src}/interfaces/src/actuator.cpp
  ${src}/interfaces/src/types.cpp
  ${src}/core/config/src/config.cpp
  ${src}/core/config/src/yaml_structure.cpp
  ${src}/core/host/src/param_binding.cpp
  ${src}/core/host/src/manifest.cpp
  ${src}/core/util/src/did_you_mean.cpp
  ${src}/core/host/src/plugin_error.cpp
  ${src}/core/host/src/plugin_table_check.cpp
  ${src}/core/geometry/src/mesh_io.cpp
  ${src}/core/geometry/src/assimp_read.cpp
  ${src}/core/geometry/src/assimp_read_child.cpp
  ${src}/core/geometry/src/assimp_read_cache.cpp
  ${src}/core/geometry/src/child_process.cpp
  ${src}/core/geometry/src/ply_list_check.cpp
  ${src}/core/geometry/src/mesh_check.cpp
  ${src}/core/kinematics/src/bounded_yaml.cpp
  ${src}/core/kinematics/src/hand_loader.cpp
  ${src}/core/kinematics/src/forward.cpp
  ${src}/drivers/herkulex/src/protocol.cpp
  ${src}/drivers/herkulex/src/codec.cpp
  ${src}/drivers/herkulex/src/stream_parser.cpp)
target_include_directories(graspkit_fuzz_code PUBLIC
  ${src}/interfaces ${src}/core/config/include ${src}/core/host/include ${src}/core/util/include
  ${src}/core/host/src ${src}/core/geometry/include
  ${src}/core/kinematics/include ${src}/drivers/herkulex/include ${urdfdom_INCLUDE_DIRS})
target_compile_options(graspkit_fuzz_code PUBLIC -fsanitize=fuzzer-no-link)
target_link_libraries(graspkit_fuzz_code PUBLIC Eigen3::Eigen yaml-cpp assimp::assimp
                      ${urdfdom_LIBRARIES} graspkit_warnings)

foreach(target config manifest plugin_table herkulex mesh hand)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE graspkit_fuzz_code)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_targets DEPENDS fuzz_config fuzz_manifest fuzz_plugin_table fuzz_herkulex
                                       fuzz_mesh fuzz_hand)
