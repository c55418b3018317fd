# render: OpenGL 3.3 core through the glad loader only. Never GLFW, OSMesa or ImGui: it draws into
# whatever context its caller made current. The shaders are embedded, so quatview runs from anywhere.
include(${PROJECT_SOURCE_DIR}/scripts/cmake/embed_shaders.cmake)
quatview_module(render EXTRA ${QUATVIEW_EMBEDDED_SHADERS})
target_link_libraries(render PUBLIC glad mesh glm::glm)
