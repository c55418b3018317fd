# mesh: the plain data gltf/ produces and render/ consumes, and the procedural shapes (GLM only).
quatview_module(mesh)
target_link_libraries(mesh PUBLIC glm::glm)
