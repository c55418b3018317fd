# Tests of library/: the public API through the libraries a program links (quatview::rotation,
# quatview::trackball), and the installed package used by the examples (consumers_test.py).
add_executable(library_tests rotation_api_test.cpp trackball_api_test.cpp)
target_link_libraries(library_tests PRIVATE quatview::trackball GTest::gtest_main)
gtest_discover_tests(library_tests PROPERTIES LABELS library)

# Needs the default target built (it installs everything). Not in sanitizer or fuzzing builds: their
# instrumented libraries would need the same flags in the examples, which build like any other project.
if(NOT QUATVIEW_SANITIZE AND NOT QUATVIEW_FUZZ)
  add_test(NAME library.consumers
           COMMAND ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/consumers_test.py ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(library.consumers PROPERTIES LABELS library TIMEOUT 300 ENVIRONMENT QUATVIEW_GL_CHECKS=1)
endif()
