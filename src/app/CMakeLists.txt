# app: wires the modules: the Viewer, the CLI subcommands, and main.cpp as a short recipe.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(app ${APP_SOURCES})
target_include_directories(app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(app PUBLIC json math trackball gltf image render platform ui)

add_executable(quatview main.cpp)
target_link_libraries(quatview PRIVATE app)
set_target_properties(quatview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
