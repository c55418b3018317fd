# embed_glfw: quatview's trackball in a program of your own. Build it against an installed quatview:
#   cmake -S examples/embed_glfw -B build-embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-embed
# (PREFIX is where `cmake --install` put quatview; not needed for /usr or /usr/local).
cmake_minimum_required(VERSION 3.22)
project(embed_glfw LANGUAGES CXX)

find_package(quatview REQUIRED COMPONENTS trackball)  # brings GLM through find_dependency
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED)

add_executable(embed_glfw main.cpp)
target_link_libraries(embed_glfw PRIVATE quatview::trackball glfw OpenGL::GL)
