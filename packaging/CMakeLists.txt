# packaging: quatview as a desktop program. The build tree mirrors the installed share/ folder
# (build/share/...), so build/quatview finds its assets the same way PREFIX/bin/quatview does, and
# `cmake --install` copies: bin/quatview, share/quatview/ (the bundled model; the shaders are embedded),
# the desktop entry, the glTF MIME types, the icon (rendered by quatview), the man page (generated from
# the --help texts) and the docs: the install component `program`. The libraries for other programs
# (library/) install theirs as `dev`. `cpack -G DEB` in the build folder makes a .deb of each: quatview
# and quatview-dev.
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME program)
set(share ${CMAKE_BINARY_DIR}/share)
set(bundled_model ${share}/quatview/quatview_plane.glb)
set(man_page ${share}/man/man1/quatview.1)
# Build-time runs of quatview under a sanitizer must not fail the build on Mesa's own leaks.
set(run_quiet ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0)

add_custom_command(OUTPUT ${bundled_model}
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/assets/quatview_plane.glb ${bundled_model}
  DEPENDS ${PROJECT_SOURCE_DIR}/assets/quatview_plane.glb
  COMMENT "Staging the bundled model in share/quatview" VERBATIM)
add_custom_target(bundled_assets DEPENDS ${bundled_model})
add_dependencies(quatview bundled_assets)

# The icon in the sizes desktops look for first (48x48 is the hicolor theme's required one).
set(icons)
foreach(size 48 128 256)
  set(icon ${share}/icons/hicolor/${size}x${size}/apps/quatview.png)
  add_custom_command(OUTPUT ${icon}
    COMMAND ${run_quiet} ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_icon.py
            $<TARGET_FILE:quatview> ${bundled_model} ${size} ${icon}
    DEPENDS quatview ${bundled_model} ${CMAKE_CURRENT_SOURCE_DIR}/make_icon.py
    COMMENT "Rendering the ${size}x${size} icon with quatview" VERBATIM)
  install(FILES ${icon} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  list(APPEND icons ${icon})
endforeach()
add_custom_command(OUTPUT ${man_page}
  COMMAND ${run_quiet} ${QUATVIEW_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/help_to_man.py
          $<TARGET_FILE:quatview> ${PROJECT_VERSION} ${PROJECT_DESCRIPTION} ${man_page}
  DEPENDS quatview ${CMAKE_CURRENT_SOURCE_DIR}/help_to_man.py
  COMMENT "Writing quatview.1 from the --help texts" VERBATIM)
add_custom_target(desktop_files ALL DEPENDS ${icons} ${man_page})

install(TARGETS quatview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${bundled_model} DESTINATION ${CMAKE_INSTALL_DATADIR}/quatview)
install(FILES quatview.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES quatview-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME quatview.xml)
install(FILES ${man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# `cpack -G DEB`: a .deb of the same install, depending on the Debian libraries the binary links
# (found by dpkg-shlibdeps) and on libosmesa6, which quatview opens at run time for headless pictures;
# and quatview-dev with the headers, static libraries, CMake and pkg-config files, which need GLM's headers.
set(CPACK_PACKAGE_NAME quatview)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "quatview maintainers")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL program dev)
set(CPACK_DEBIAN_PROGRAM_PACKAGE_NAME quatview)
set(CPACK_DEBIAN_PROGRAM_PACKAGE_DEPENDS "libosmesa6")
set(CPACK_DEBIAN_PROGRAM_PACKAGE_RECOMMENDS "fonts-dejavu-core")  # the panels' glyphs beyond ASCII
set(CPACK_DEBIAN_DEV_PACKAGE_NAME quatview-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
if(BUILD_SHARED_LIBS)
  set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libglm-dev, quatview (= ${PROJECT_VERSION})")  # the .so files
else()
  set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libglm-dev")
endif()
set(CPACK_COMPONENT_DEV_DESCRIPTION "quatview's rotation and trackball libraries: headers, static libraries, CMake and pkg-config files")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
include(CPack)
