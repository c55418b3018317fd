# Tests of src/fileio: outputs committed together or not at all, temporaries within NAME_MAX, new names
# that replace nothing, bounded whole-file reads, the desktop's settings and pictures folders.
file(GLOB FILEIO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(fileio_tests ${FILEIO_TEST_SOURCES})
target_include_directories(fileio_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/image)
target_link_libraries(fileio_tests PRIVATE fileio GTest::gtest_main)
gtest_discover_tests(fileio_tests PROPERTIES LABELS fileio)
