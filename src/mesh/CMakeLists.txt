# mesh: the plain data gltf/ produces and render/ consumes, the procedural shapes (GLM only), and the
# drawing order (meshoptimizer).
quatview_module(mesh)
target_link_libraries(mesh PUBLIC glm::glm PRIVATE meshoptimizer::meshoptimizer)
