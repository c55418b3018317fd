// cli.h: `quatview [COMMAND] ...` dispatch. With no command it opens the viewer.
#pragma once

namespace qv {

// Returns the process exit code: 0 success, 1 runtime failure (no display, no GL), 2 bad input.
int run_cli(int argc, char** argv);

}  // namespace qv
