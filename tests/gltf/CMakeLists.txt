# Tests of src/gltf: unit tests of the loader's parts, the real Khronos samples, and the hostile corpus
# (generated at build time by make_hostile_corpus.py into the build tree, never committed).
find_program(QUATVIEW_GLTFPACK gltfpack)
set(HOSTILE_CORPUS_DIR ${CMAKE_CURRENT_BINARY_DIR}/hostile_corpus)
add_custom_command(
  OUTPUT ${HOSTILE_CORPUS_DIR}/manifest.tsv
  COMMAND ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_hostile_corpus.py ${HOSTILE_CORPUS_DIR}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_hostile_corpus.py
  COMMENT "Generating the hostile glTF corpus")
add_custom_target(gltf_hostile_corpus DEPENDS ${HOSTILE_CORPUS_DIR}/manifest.tsv)

file(GLOB GLTF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gltf_tests ${GLTF_TEST_SOURCES})
target_link_libraries(gltf_tests PRIVATE gltf GTest::gtest_main)
add_dependencies(gltf_tests gltf_hostile_corpus)
target_compile_definitions(gltf_tests PRIVATE
  QUATVIEW_SAMPLES_DIR="${QUATVIEW_SAMPLES_DIR}"
  HOSTILE_CORPUS_DIR="${HOSTILE_CORPUS_DIR}"
  QUATVIEW_GLTFPACK="$<IF:$<BOOL:${QUATVIEW_GLTFPACK}>,${QUATVIEW_GLTFPACK},>")
gtest_discover_tests(gltf_tests PROPERTIES LABELS gltf)

quatview_fuzzer(load_model_fuzzer SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/load_model_fuzzer.cpp LIBRARIES gltf)
