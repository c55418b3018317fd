# image: PNG read/write and golden-image comparison.
file(GLOB IMAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(image ${IMAGE_SOURCES})
target_include_directories(image PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(image PRIVATE PkgConfig::STB)
