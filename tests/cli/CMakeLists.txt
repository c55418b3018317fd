# The quatview binary as a user runs it: exit codes, one-line errors, output files. The same executable
# serves the window (tests/window) and the headless commands tested here.
add_executable(cli_tests ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cpp)
target_link_libraries(cli_tests PRIVATE image json GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  QUATVIEW_BINARY="$<TARGET_FILE:quatview>"
  QUATVIEW_BUNDLED_MODEL="${PROJECT_SOURCE_DIR}/assets/quatview_plane.glb"
  QUATVIEW_SAMPLES_DIR="${QUATVIEW_SAMPLES_DIR}"
  QUATVIEW_HOSTILE_DIR="${CMAKE_BINARY_DIR}/tests/gltf/hostile_corpus/models")
add_dependencies(cli_tests quatview gltf_hostile_corpus)
# QUATVIEW_GL_CHECKS=1: a GL error makes `quatview render` fail (render/gl_errors.h), so the test sees it.
# (ENVIRONMENT before DISCOVERY_TIMEOUT: that keyword ends the PROPERTIES list.)
# XDG_CONFIG_HOME: a viewer started by a test keeps its settings in the build tree, never the user's.
gtest_discover_tests(cli_tests PROPERTIES LABELS cli
                     ENVIRONMENT "QUATVIEW_GL_CHECKS=1;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config" DISCOVERY_TIMEOUT 60)

# The subcommands called in-process, with their streams captured.
# One file per `quatview rotation` subcommand, as src/cli/rotation_*.cpp; rotation_lecture_test.cpp holds the
# lecture's worked examples across them.
add_executable(cli_command_tests ${CMAKE_CURRENT_SOURCE_DIR}/generate_command_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/info_command_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/asset_paths_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/rotation_command_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rotation_convert_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/rotation_compose_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rotation_apply_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/rotation_interpolate_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/rotation_about_axis_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/rotation_change_basis_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rotation_flops_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/rotation_lecture_test.cpp)
target_link_libraries(cli_command_tests PRIVATE cli GTest::gtest_main)
target_compile_definitions(cli_command_tests PRIVATE QUATVIEW_DATA_FROM_BIN="${QUATVIEW_DATA_FROM_BIN}")
gtest_discover_tests(cli_command_tests PROPERTIES LABELS cli)

# Testing your own models with the binary: render --reference / --trace / --reference-trace, picture
# sequences and `quatview compare`, run as a user's CI runs them (tests/hostile's process runner).
add_executable(model_testing_cli_tests ${CMAKE_CURRENT_SOURCE_DIR}/render_reference_test.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/compare_command_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/render_sequence_test.cpp
               ${PROJECT_SOURCE_DIR}/tests/hostile/run_process.cpp)
target_include_directories(model_testing_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/hostile
                           ${PROJECT_SOURCE_DIR}/tests/image)
target_link_libraries(model_testing_cli_tests PRIVATE image json GTest::gtest_main)
target_compile_definitions(model_testing_cli_tests PRIVATE
  QUATVIEW_BINARY="$<TARGET_FILE:quatview>"
  QUATVIEW_BUNDLED_MODEL="${PROJECT_SOURCE_DIR}/assets/quatview_plane.glb")
add_dependencies(model_testing_cli_tests quatview)
gtest_discover_tests(model_testing_cli_tests PROPERTIES LABELS cli ENVIRONMENT QUATVIEW_GL_CHECKS=1 DISCOVERY_TIMEOUT 60)

# docs/testing-your-models.md: its shell and CMake examples, taken from the page, run as written.
add_test(NAME cli.docs_testing_your_models
         COMMAND ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs_example_test.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:quatview> ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND})
set_tests_properties(cli.docs_testing_your_models PROPERTIES LABELS cli ENVIRONMENT QUATVIEW_GL_CHECKS=1)

# quatview trackball-lab as a user runs it: the table for every named path, JSON, bad input, --out.
add_executable(trackball_lab_cli_tests ${CMAKE_CURRENT_SOURCE_DIR}/trackball_lab_cli_test.cpp
               ${PROJECT_SOURCE_DIR}/tests/hostile/run_process.cpp)
target_include_directories(trackball_lab_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/hostile)
target_link_libraries(trackball_lab_cli_tests PRIVATE image json GTest::gtest_main)
target_compile_definitions(trackball_lab_cli_tests PRIVATE QUATVIEW_BINARY="$<TARGET_FILE:quatview>")
add_dependencies(trackball_lab_cli_tests quatview)
gtest_discover_tests(trackball_lab_cli_tests PROPERTIES LABELS cli ENVIRONMENT QUATVIEW_GL_CHECKS=1 DISCOVERY_TIMEOUT 60)
