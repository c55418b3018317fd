# Tests of src/ui: the panels' pure logic (typed input, number formats, layout, ini settings) and ImGui
# frames run headless (a context, fonts built, no renderer) to prove every panel draws.
file(GLOB UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(ui_tests ${UI_TEST_SOURCES})
target_link_libraries(ui_tests PRIVATE ui GTest::gtest_main)
gtest_discover_tests(ui_tests PROPERTIES LABELS ui)

quatview_fuzzer(settings_ini_fuzzer SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/settings_ini_fuzzer.cpp LIBRARIES ui fileio)
