# Tests of src/lab: the trackball lab's measures against closed forms computed here, independently.
add_executable(lab_tests ${CMAKE_CURRENT_SOURCE_DIR}/trackball_lab_test.cpp)
target_link_libraries(lab_tests PRIVATE lab GTest::gtest_main)
gtest_discover_tests(lab_tests PROPERTIES LABELS lab)
