# platform: the hosts. glfw_window (window, context, input) and osmesa_context (offscreen; libOSMesa is
# opened at run time, so the windowed process never loads it).
quatview_module(platform)
target_include_directories(platform PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(platform PUBLIC input render PRIVATE image fileio glfw ${CMAKE_DL_LIBS})
