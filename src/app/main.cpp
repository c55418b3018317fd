// quatview: an OpenGL virtual-trackball viewer for glTF models, and its headless commands.
#include "app/cli.h"

int main(int argc, char** argv) { return qv::run_cli(argc, argv); }
