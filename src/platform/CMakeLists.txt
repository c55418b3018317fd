# platform: the hosts. glfw_window (window, context, input) and osmesa_context (offscreen; libOSMesa is
# opened at run time, so the windowed process never loads it).
file(GLOB PLATFORM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(platform ${PLATFORM_SOURCES})
target_include_directories(platform PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(platform PUBLIC glad PRIVATE glfw ${CMAKE_DL_LIBS})
