# Tests of src/fileio that need no process of their own (the hostile-CLI suite runs the binary).
add_executable(fileio_tests ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file_set_test.cpp)
target_include_directories(fileio_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/image)
target_link_libraries(fileio_tests PRIVATE fileio GTest::gtest_main)
gtest_discover_tests(fileio_tests PROPERTIES LABELS fileio)
