# image: PNG read/write and golden-image comparison.
quatview_module(image)
target_link_libraries(image PRIVATE PkgConfig::STB)
