# Tests of src/mesh (procedural shapes, bounds, interaction levels of detail, the still frame's level, drawing order), and of the
# .glb writer that stores them (src/gltf/write_glb.h) including the committed default model in assets/.
add_executable(mesh_tests shapes_test.cpp mesh_bounds_test.cpp mesh_lod_test.cpp mesh_optimize_test.cpp still_level_test.cpp
               mesh_properties.cpp)
target_link_libraries(mesh_tests PRIVATE mesh GTest::gtest_main)
gtest_discover_tests(mesh_tests PROPERTIES LABELS mesh)

add_executable(glb_writer_tests write_glb_test.cpp default_asset_test.cpp glb_reader.cpp mesh_properties.cpp)
target_link_libraries(glb_writer_tests PRIVATE gltf json mesh GTest::gtest_main)
target_compile_definitions(glb_writer_tests PRIVATE QUATVIEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(glb_writer_tests PROPERTIES LABELS mesh)
