file(GLOB APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(app_tests ${APP_TEST_SOURCES})
target_link_libraries(app_tests PRIVATE app GTest::gtest_main)
gtest_discover_tests(app_tests PROPERTIES LABELS app)
