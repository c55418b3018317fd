cmake_minimum_required(VERSION 3.22)
project(quatview VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(QUATVIEW_TESTS "Build the tests" ON)
option(QUATVIEW_BENCH "Build the benchmarks" ON)
option(QUATVIEW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(QUATVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

# --- Dependencies: Debian packages only (scripts/deps installs them) ---
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_program(QUATVIEW_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

include(scripts/cmake/glad.cmake)

# Shaders are embedded into the binary, so quatview runs from anywhere.
include(scripts/cmake/embed_shaders.cmake)

add_subdirectory(src/json)
add_subdirectory(src/mesh)
add_subdirectory(src/math)
add_subdirectory(src/trackball)
add_subdirectory(src/gltf)
add_subdirectory(src/image)
add_subdirectory(src/render)
add_subdirectory(src/platform)
add_subdirectory(src/ui)
add_subdirectory(src/app)

if(QUATVIEW_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

