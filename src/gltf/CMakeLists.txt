# gltf: the only place that includes tinygltf. Returns plain MeshData or an error sentence.
quatview_module(gltf)
target_link_libraries(gltf PUBLIC mesh PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB)
