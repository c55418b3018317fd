# Tests of src/lessons: the demonstrations' models (gimbals, presets, rings, the interpolation player,
# quaternion space, drift), without ImGui.
file(GLOB LESSONS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(lessons_tests ${LESSONS_TEST_SOURCES})
target_link_libraries(lessons_tests PRIVATE lessons GTest::gtest_main)
gtest_discover_tests(lessons_tests PROPERTIES LABELS lessons)
