# trackball: pointer events in, unit quaternion out. Math only: no GL, no window.
file(GLOB TRACKBALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(trackball ${TRACKBALL_SOURCES})
target_include_directories(trackball PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(trackball PUBLIC math)
