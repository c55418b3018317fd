# Tests of src/json: the strict parser and the round-tripping writer.
add_executable(json_tests ${CMAKE_CURRENT_SOURCE_DIR}/json_test.cpp)
target_link_libraries(json_tests PRIVATE json GTest::gtest_main)
gtest_discover_tests(json_tests PROPERTIES LABELS json)
