cmake_minimum_required(VERSION 3.22)
project(quatview VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "a virtual-trackball viewer for glTF models and a toolkit for 3D rotations")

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
option(QUATVIEW_FUZZ "Build the libFuzzer targets (clang only; everything instrumented with ASan + UBSan)" OFF)

if(QUATVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(QUATVIEW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QUATVIEW_FUZZ needs clang's libFuzzer: configure with the fuzz preset (clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
option(QUATVIEW_WERROR "Treat warnings in quatview's own code as errors (scripts/test turns it on)" OFF)
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)
if(QUATVIEW_WERROR)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()

# A libFuzzer target beside the tests of what it fuzzes; `cmake --build B --target fuzzers` builds all.
if(QUATVIEW_FUZZ)
  add_custom_target(fuzzers)
endif()
function(quatview_fuzzer name)
  if(NOT QUATVIEW_FUZZ)
    return()
  endif()
  # HEADERS: modules whose sources are compiled in directly (not linked), so their headers are needed.
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;HEADERS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES})
  foreach(module IN LISTS ARG_HEADERS)
    target_include_directories(${name} PRIVATE ${CMAKE_BINARY_DIR}/modules/${module})
  endforeach()
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(fuzzers ${name})
endfunction()

# --- Dependencies: Debian packages only (scripts/deps installs them) ---
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tl-expected REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(draco REQUIRED)          # KHR_draco_mesh_compression
find_package(meshoptimizer REQUIRED)  # EXT_meshopt_compression
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_program(QUATVIEW_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

include(scripts/cmake/glad.cmake)
include(scripts/cmake/imgui_backend.cmake)

# The install layout; the binary finds its data folder relative to its own (src/cli/asset_paths.cpp).
include(GNUInstallDirs)
file(RELATIVE_PATH QUATVIEW_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/quatview)

# One library per src/ folder, from the .cpp files in it (EXTRA: generated sources).
file(WRITE ${CMAKE_BINARY_DIR}/generated/empty_module.cpp "// a module with no sources yet\n")
function(quatview_module name)
  cmake_parse_arguments(ARG "" "" "EXCLUDE;EXTRA" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
  foreach(excluded IN LISTS ARG_EXCLUDE)
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${excluded})
  endforeach()
  if(NOT sources AND NOT ARG_EXTRA)
    set(sources ${CMAKE_BINARY_DIR}/generated/empty_module.cpp)
  endif()
  add_library(${name} STATIC ${sources} ${ARG_EXTRA})
  # Each module's headers are reachable only through its target: build/modules/<name>/<name> links to
  # src/<name>, so `#include "<name>/x.h"` compiles only in code that links <name> (directly or through
  # a module that uses it publicly). Using a module means linking it.
  set(root ${CMAKE_BINARY_DIR}/modules/${name})
  file(MAKE_DIRECTORY ${root})
  if(NOT EXISTS ${root}/${name})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${name} SYMBOLIC)
  endif()
  target_include_directories(${name} PUBLIC ${root})
endfunction()

add_subdirectory(src/error)
add_subdirectory(src/text)
add_subdirectory(src/fileio)
add_subdirectory(src/json)
add_subdirectory(src/input)
add_subdirectory(src/mesh)
add_subdirectory(src/math)
add_subdirectory(src/trackball)
add_subdirectory(src/lessons)
add_subdirectory(src/lab)
add_subdirectory(src/gltf)
add_subdirectory(src/image)
add_subdirectory(src/render)
add_subdirectory(src/platform)
add_subdirectory(src/ui)
add_subdirectory(src/report)
add_subdirectory(src/viewer)
add_subdirectory(src/scripts)
add_subdirectory(src/hosts)
add_subdirectory(src/cli)
add_subdirectory(library)  # quatview::rotation and quatview::trackball for other programs

# The one binary: the window's recipe (src/main.cpp) and the headless subcommands.
add_executable(quatview src/main.cpp)
target_link_libraries(quatview PRIVATE cli hosts viewer)
set_target_properties(quatview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_subdirectory(packaging)

if(QUATVIEW_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

