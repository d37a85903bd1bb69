# graspkit view (issue 16): results -> one self-contained HTML page (docs/view.md).
# three.js r111 comes from Debian's libjs-three; its folder is compiled in and read when a page
# is written.
find_path(GRASPKIT_THREE_JS_DIR NAMES three.min.js examples/js/controls/OrbitControls.js
          PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
if(NOT GRASPKIT_THREE_JS_DIR)
  message(FATAL_ERROR "three.js r111 not found in /usr/share/javascript/three: "
                      "apt-get install libjs-three (scripts/setup)")
endif()

set(assets_dir "${CMAKE_CURRENT_SOURCE_DIR}/assets")
set(generated "${CMAKE_CURRENT_BINARY_DIR}/generated")
add_custom_command(
  OUTPUT "${generated}/view_assets.cpp" "${generated}/view_assets.hpp"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${generated}"
  COMMAND "${CMAKE_COMMAND}" -DOUT=${generated}/view_assets.cpp -DHEADER=${generated}/view_assets.hpp
          "-DASSETS=kPageHtml=${assets_dir}/page.html\;kViewCss=${assets_dir}/view.css\;kViewJs=${assets_dir}/view.js"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake"
  DEPENDS "${assets_dir}/page.html" "${assets_dir}/view.css" "${assets_dir}/view.js"
          "${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake"
  COMMENT "Embedding the graspkit view page")

add_library(graspkit_view STATIC
  compare_scene.cpp
  csv_table.cpp
  hand_geometry.cpp
  page.cpp
  plan_epsilon.cpp
  plan_panel.cpp
  plan_scene.cpp
  run_scene.cpp
  view_document.cpp
  "${generated}/view_assets.cpp")
target_include_directories(graspkit_view PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" PRIVATE "${generated}")
target_compile_definitions(graspkit_view PRIVATE GRASPKIT_THREE_JS_DIR="${GRASPKIT_THREE_JS_DIR}")
target_link_libraries(graspkit_view PUBLIC graspkit::core nlohmann_json::nlohmann_json fmt::fmt
                                    PRIVATE graspkit_warnings)
set_target_properties(graspkit_view PROPERTIES POSITION_INDEPENDENT_CODE ON
  UNITY_BUILD ${GRASPKIT_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE ${GRASPKIT_UNITY_BATCH_SIZE})
