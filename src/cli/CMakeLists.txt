# cli: the command line: one file per subcommand, the window's options, the argument parser and the
# process's streams and exit codes.
quatview_module(cli)
target_link_libraries(cli PUBLIC hosts scripts report gltf mesh image fileio text math json)
target_compile_definitions(cli PRIVATE QUATVIEW_DATA_FROM_BIN="${QUATVIEW_DATA_FROM_BIN}" QUATVIEW_VERSION="${PROJECT_VERSION}")
