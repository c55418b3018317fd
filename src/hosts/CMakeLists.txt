# hosts: where the viewer runs: the window session (GLFW) and the headless render (OSMesa), and Dear
# ImGui's context and backends for both.
quatview_module(hosts)
target_link_libraries(hosts PUBLIC viewer scripts platform image fileio imgui_gl3_backend PRIVATE text glfw)
