# Event scripts: the format, the recorder and the replay through Viewer::handle; STATE.json.
add_executable(scripts_tests ${CMAKE_CURRENT_SOURCE_DIR}/event_script_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/one_truth_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/turntable_script_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/script_replay_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/trajectory_trace_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/settings_fields_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/viewer_command_test.cpp)
target_include_directories(scripts_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/image)
target_link_libraries(scripts_tests PRIVATE scripts GTest::gtest_main)
# The docs the settings table is compared with.
target_compile_definitions(scripts_tests PRIVATE QUATVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scripts_tests PROPERTIES LABELS scripts)

# The parser's own sources, not the whole scripts library: the fuzz build then instruments no GL, window or UI.
quatview_fuzzer(event_script_fuzzer
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/event_script_fuzzer.cpp ${PROJECT_SOURCE_DIR}/src/scripts/event_script.cpp
          ${PROJECT_SOURCE_DIR}/src/scripts/line_parser.cpp ${PROJECT_SOURCE_DIR}/src/scripts/settings_lines.cpp
          ${PROJECT_SOURCE_DIR}/src/scripts/command_lines.cpp ${PROJECT_SOURCE_DIR}/src/viewer/viewer_command.cpp
          ${PROJECT_SOURCE_DIR}/src/image/render_size.cpp
  LIBRARIES json input math trackball fileio text HEADERS scripts image viewer)
