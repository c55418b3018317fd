# math: rotations on GLM (representations, conversions, Euler conventions, interpolation, rotation about
# a line). No GL, no I/O.
file(GLOB MATH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(math ${MATH_SOURCES})
target_include_directories(math PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(math PUBLIC glm::glm)
