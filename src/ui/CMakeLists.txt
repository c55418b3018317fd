# ui: Dear ImGui panels over settings structs. No GL calls.
quatview_module(ui)
target_link_libraries(ui PUBLIC PkgConfig::IMGUI math trackball lab lessons)
