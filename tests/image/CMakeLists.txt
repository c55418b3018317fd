# Tests of src/image (PNG I/O, comparison) and of the golden-image harness in tests/support built on it.
file(GLOB IMAGE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(image_tests ${IMAGE_TEST_SOURCES})
target_link_libraries(image_tests PRIVATE image test_support GTest::gtest_main)
gtest_discover_tests(image_tests PROPERTIES LABELS image)
