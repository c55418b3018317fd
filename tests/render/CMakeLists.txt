# Render tests run headless through OSMesa: the vertex shader against the CPU composite (transform
# feedback), and screenshot tests against goldens in tests/render/goldens/.
add_executable(render_tests ${CMAKE_CURRENT_SOURCE_DIR}/shader_rotation_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/draw_test.cpp)
target_link_libraries(render_tests PRIVATE render platform math GTest::gtest_main)
gtest_discover_tests(render_tests PROPERTIES LABELS render DISCOVERY_TIMEOUT 60)
