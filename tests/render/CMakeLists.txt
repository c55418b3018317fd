# Render tests run headless through OSMesa: the vertex shader against the CPU composite (transform
# feedback), drawing basics, GL objects' lifetimes, and screenshot tests against goldens in
# tests/render/goldens/. Any GL error fails the test that caused it (support/gl_test_main.cpp). The tests of
# render may call GL themselves (transform feedback, glIs*), so they link glad; nothing else does.
add_executable(render_tests ${CMAKE_CURRENT_SOURCE_DIR}/shader_rotation_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/draw_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/replay_screenshot_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/pick_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/gl_object_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/line_renderer_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/layout_report_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/tangent_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/frame_layers_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/frame_parts_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/input_wait_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/still_level_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/panel_font_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/side_by_side_test.cpp)
target_link_libraries(render_tests PRIVATE hosts scripts test_support gl_test_main glad)
target_compile_definitions(render_tests PRIVATE
  QUATVIEW_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/goldens"
  QUATVIEW_SAMPLES_DIR="${QUATVIEW_SAMPLES_DIR}"
  QUATVIEW_SCRIPT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts"
  QUATVIEW_PANELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/panels"
  QUATVIEW_BUNDLED_MODEL="${PROJECT_SOURCE_DIR}/assets/quatview_plane.glb"
  QUATVIEW_GLTFPACK="$<IF:$<BOOL:${QUATVIEW_GLTFPACK}>,${QUATVIEW_GLTFPACK},>")
gtest_discover_tests(render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)
