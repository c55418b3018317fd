# The quatview binary under abuse, as a careless user or an attacker runs it: outputs that are inputs,
# devices, FIFOs and symlinks; writes that fail or are killed; huge, endless and hostile inputs; full and
# closed stdout. Every run has a timeout and its peak memory is measured (wait4), so a hang or a blow-up
# fails the test instead of stalling ctest.
add_executable(hostile_cli_tests hostile_cli_test.cpp hostile_inputs_test.cpp hostile_exits_test.cpp hostile_outputs_test.cpp hostile_signals_test.cpp run_process.cpp)
target_include_directories(hostile_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/image)
find_package(Threads REQUIRED)
target_link_libraries(hostile_cli_tests PRIVATE image gltf Threads::Threads GTest::gtest_main)
target_compile_definitions(hostile_cli_tests PRIVATE
  QUATVIEW_BINARY="$<TARGET_FILE:quatview>"
  QUATVIEW_BUNDLED_MODEL="${PROJECT_SOURCE_DIR}/assets/quatview_plane.glb"
  QUATVIEW_SANITIZED=$<BOOL:${QUATVIEW_SANITIZE}>)
add_dependencies(hostile_cli_tests quatview)
# XDG_CONFIG_HOME: a viewer started by a test keeps its settings in the build tree, never the user's (the
# tests that start one give each run a folder of its own).
set(hostile_environment QUATVIEW_GL_CHECKS=1 XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-config)
if(QUATVIEW_SANITIZE)
  # The sanitized binary still reports memory errors, but not leaks: LeakSanitizer's tracer crashes under
  # these tests' ulimits and parallel writers. Leaks are checked in-process by the unit tests.
  list(APPEND hostile_environment ASAN_OPTIONS=detect_leaks=0:abort_on_error=1)
endif()
gtest_discover_tests(hostile_cli_tests DISCOVERY_TIMEOUT 60)

find_package(Threads REQUIRED)
# The model folder under a symlink-swapping attacker, in-process (thousands of loads in a second).
add_executable(model_folder_race_tests model_folder_race_test.cpp)
target_include_directories(model_folder_race_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/image)
target_link_libraries(model_folder_race_tests PRIVATE gltf Threads::Threads GTest::gtest_main)
gtest_discover_tests(model_folder_race_tests)

# Budgets per model and per command, and text from outside escaped on every stream: the binary again, on
# the generated hostile glTF corpus and on files written at test time.
add_executable(budget_cli_tests budget_cli_test.cpp run_process.cpp)
target_include_directories(budget_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/image)
target_link_libraries(budget_cli_tests PRIVATE GTest::gtest_main)
target_compile_definitions(budget_cli_tests PRIVATE
  QUATVIEW_BINARY="$<TARGET_FILE:quatview>"
  QUATVIEW_BUNDLED_MODEL="${PROJECT_SOURCE_DIR}/assets/quatview_plane.glb"
  HOSTILE_CORPUS_DIR="${PROJECT_BINARY_DIR}/tests/gltf/hostile_corpus"
  QUATVIEW_SANITIZED=$<BOOL:${QUATVIEW_SANITIZE}>)
add_dependencies(budget_cli_tests quatview gltf_hostile_corpus)
gtest_discover_tests(budget_cli_tests DISCOVERY_TIMEOUT 60)

# Lists (labels, the environment) are set on the discovered tests by discovered_test_lists (tests/CMakeLists.txt).
discovered_test_lists(hostile_cli TARGETS hostile_cli_tests budget_cli_tests LABELS cli hostile
                      ENVIRONMENT ${hostile_environment})
discovered_test_lists(hostile_race TARGETS model_folder_race_tests LABELS gltf hostile)
