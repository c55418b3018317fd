# render: OpenGL 3.3 core through the glad loader only. Never GLFW, OSMesa or ImGui: it draws into
# whatever context its caller made current.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(render ${RENDER_SOURCES} ${QUATVIEW_EMBEDDED_SHADERS})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(render PUBLIC glad mesh glm::glm)
