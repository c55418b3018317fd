# gltf: the only place that includes tinygltf. Returns plain MeshData or an error sentence.
file(GLOB GLTF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gltf ${GLTF_SOURCES})
target_include_directories(gltf PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gltf PUBLIC mesh PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB)
