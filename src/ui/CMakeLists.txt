# ui: Dear ImGui panels over settings structs. No GL calls.
file(GLOB UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ui ${UI_SOURCES})
target_include_directories(ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ui PUBLIC PkgConfig::IMGUI math trackball)
