# gltf: the only place that includes tinygltf. Returns plain MeshData or an error sentence.
# json (std only) parses the document once before tinygltf does, to refuse what tinygltf mishandles.
quatview_module(gltf)
# TinyGLTF before draco, and nothing links draco ahead of gltf: Debian's libdraco.so exports a tinygltf of its
# own (234 symbols), and whichever library comes first supplies them (a test linking draco first crashed).
target_link_libraries(gltf PUBLIC mesh error PRIVATE json fileio text TinyGLTF::TinyGLTF PkgConfig::STB
                      draco::draco meshoptimizer::meshoptimizer)
