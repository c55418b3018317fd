# Viewer::handle, the viewer's logic and its scene draw parameters and key, without GL or a window.
add_executable(viewer_tests ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/frame_quality_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/typing_keys_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scene_params_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/empty_scene_text_test.cpp)
target_link_libraries(viewer_tests PRIVATE viewer GTest::gtest_main)
gtest_discover_tests(viewer_tests PROPERTIES LABELS viewer)
