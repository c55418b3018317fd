#include "app/cli.h"

#include <cstdio>
#include <string>

namespace qv {

int run_cli(int argc, char** argv) {
  (void)argc;
  (void)argv;
  std::fprintf(stderr, "quatview: not built yet\n");
  return 1;
}

}  // namespace qv
