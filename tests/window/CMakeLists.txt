# The real window under Xvfb, driven by xdotool: it opens, shows the model, a drag rotates it the way the
# trackball says, and the picture at rest is the full still frame. Needs xvfb-run, xdotool and
# ImageMagick's import (scripts/deps --test installs them).
add_executable(window_tests ${CMAKE_CURRENT_SOURCE_DIR}/window_run.cpp ${CMAKE_CURRENT_SOURCE_DIR}/window_drag_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/window_frames_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/window_files_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/window_keys_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/window_fields_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/window_spin_test.cpp)
target_link_libraries(window_tests PRIVATE image json test_support GTest::gtest_main)
target_compile_definitions(window_tests PRIVATE
  QUATVIEW_BINARY="$<TARGET_FILE:quatview>"
  QUATVIEW_BUNDLED_MODEL="${PROJECT_SOURCE_DIR}/assets/quatview_plane.glb"
  QUATVIEW_WINDOW_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/drive_window.sh")
add_dependencies(window_tests quatview)
# QUATVIEW_GL_CHECKS=1: the window prints every GL error, and the test fails on it. drive_window.sh gives
# each run its own XDG_CONFIG_HOME; the one here only backs it up, so the user's settings are never touched.
gtest_discover_tests(window_tests PROPERTIES LABELS window RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)
discovered_test_lists(window TARGETS window_tests
                      ENVIRONMENT QUATVIEW_GL_CHECKS=1 XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config)
