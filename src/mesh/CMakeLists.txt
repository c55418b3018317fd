# mesh: the plain data gltf/ produces and render/ consumes (header only, GLM only).
add_library(mesh INTERFACE)
target_include_directories(mesh INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mesh INTERFACE glm::glm)
