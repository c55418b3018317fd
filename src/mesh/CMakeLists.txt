# mesh: the plain data gltf/ produces and render/ consumes, the procedural shapes (GLM only), and
# meshoptimizer's work on it: the interaction levels of detail (its simplifier) and the drawing order.
quatview_module(mesh)
target_link_libraries(mesh PUBLIC glm::glm PRIVATE meshoptimizer::meshoptimizer)
