# library: quatview's rotation maths and trackball as libraries for other programs, installed with a
# CMake package (find_package(quatview): quatview::rotation, quatview::trackball) and pkg-config files
# (quatview-rotation, quatview-trackball). Their API is the curated headers in include/quatview/; the
# code is src/math, src/text and src/trackball, compiled once for the program and reused here as object
# files, so the library and quatview compute the same numbers. Static by default; -DBUILD_SHARED_LIBS=ON
# builds shared libraries that export only what include/quatview/ marks QUATVIEW_API.
include(CMakePackageConfigHelpers)

# While the major version is 0 every minor version may change the API (semantic versioning).
set(QUATVIEW_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set(QUATVIEW_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/quatview)
set(QUATVIEW_PKGCONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
set(public_headers ${PROJECT_SOURCE_DIR}/include)
set(generated ${CMAKE_BINARY_DIR}/generated/library)
configure_file(version.h.in ${generated}/include/quatview/version.h @ONLY)

# The modules inside the libraries: their symbols stay hidden (a shared library exports its public API
# only), and a shared library needs them position independent. Neither changes the program.
set(QUATVIEW_LIBRARY_MODULES math text trackball)
set_target_properties(${QUATVIEW_LIBRARY_MODULES} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(BUILD_SHARED_LIBS)
  set_target_properties(${QUATVIEW_LIBRARY_MODULES} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()

# quatview_library(NAME SOURCES ... OBJECTS_OF modules... HEADERS_OF modules...): the library quatview::NAME,
# file libquatview-NAME, from its facade sources and the object files of OBJECTS_OF; HEADERS_OF are the
# modules whose headers the facade includes (compiling only: nothing of them reaches the installed target).
function(quatview_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;OBJECTS_OF;HEADERS_OF" ${ARGN})
  set(target quatview_${name})
  set(objects)
  foreach(module IN LISTS ARG_OBJECTS_OF)
    list(APPEND objects $<TARGET_OBJECTS:${module}>)
  endforeach()
  add_library(${target} ${ARG_SOURCES} ${objects})
  add_library(quatview::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME quatview-${name} EXPORT_NAME ${name}
    VERSION ${PROJECT_VERSION} SOVERSION ${QUATVIEW_SOVERSION}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${public_headers}> $<BUILD_INTERFACE:${generated}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  foreach(module IN LISTS ARG_HEADERS_OF)
    target_include_directories(${target} PRIVATE $<TARGET_PROPERTY:${module},INTERFACE_INCLUDE_DIRECTORIES>)
  endforeach()
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC glm::glm)
endfunction()

quatview_library(rotation SOURCES rotation/rotation.cpp
                 OBJECTS_OF math text HEADERS_OF math error text tl::expected)
quatview_library(trackball SOURCES trackball/virtual_trackball.cpp
                 OBJECTS_OF trackball HEADERS_OF trackball math error tl::expected)
target_link_libraries(quatview_trackball PUBLIC quatview_rotation)
if(BUILD_SHARED_LIBS)
  # A shared library keeps its internal code to itself: what trackball uses of math (hidden inside
  # libquatview-rotation.so) is linked in from the module, privately.
  target_link_libraries(quatview_trackball PRIVATE $<BUILD_INTERFACE:math>)
endif()

# --- Install: the dev component (headers, static libraries, CMake and pkg-config files) ---
install(TARGETS quatview_rotation quatview_trackball EXPORT quatviewTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT program NAMELINK_COMPONENT dev)
install(FILES ${public_headers}/quatview/export.h ${public_headers}/quatview/result.h
              ${public_headers}/quatview/rotation.h ${public_headers}/quatview/trackball.h
              ${generated}/include/quatview/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quatview COMPONENT dev)
install(EXPORT quatviewTargets NAMESPACE quatview:: DESTINATION ${QUATVIEW_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(quatviewConfig.cmake.in ${generated}/quatviewConfig.cmake
                              INSTALL_DESTINATION ${QUATVIEW_CMAKE_DIR})
write_basic_package_version_file(${generated}/quatviewConfigVersion.cmake VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${generated}/quatviewConfig.cmake ${generated}/quatviewConfigVersion.cmake
        DESTINATION ${QUATVIEW_CMAKE_DIR} COMPONENT dev)

# pkg-config files that find the prefix from their own place (${pcfiledir}), so any install prefix works.
file(RELATIVE_PATH QUATVIEW_PC_TO_PREFIX /prefix/${QUATVIEW_PKGCONFIG_DIR} /prefix)
function(quatview_pkgconfig name requires description)
  set(QUATVIEW_PC_NAME ${name})
  set(QUATVIEW_PC_REQUIRES ${requires})
  set(QUATVIEW_PC_DESCRIPTION ${description})
  configure_file(quatview.pc.in ${generated}/quatview-${name}.pc @ONLY)
  install(FILES ${generated}/quatview-${name}.pc DESTINATION ${QUATVIEW_PKGCONFIG_DIR} COMPONENT dev)
endfunction()
quatview_pkgconfig(rotation "glm" "quatview's rotation maths: quaternions, axis-angle, matrices, Euler angles, slerp")
quatview_pkgconfig(trackball "glm, quatview-rotation" "quatview's virtual trackball: pointer events in, a unit quaternion out")
