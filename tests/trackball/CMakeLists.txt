# Tests of src/trackball: pure functions and the Trackball's checkable behaviours (REFERENCE values).
file(GLOB TRACKBALL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(trackball_tests ${TRACKBALL_TEST_SOURCES})
target_link_libraries(trackball_tests PRIVATE trackball GTest::gtest_main)
gtest_discover_tests(trackball_tests PROPERTIES LABELS trackball)
