// cli.h: `quatview COMMAND ...` dispatch for the headless commands; without one, main.cpp opens the window.
#pragma once

namespace qv {

// True when argv[1] names a headless command (render, rotation, info, generate).
bool is_subcommand(int argc, char** argv);

// Runs that command. Exit codes: 0 success, 1 runtime failure (no GL), 2 bad input.
int run_cli(int argc, char** argv);

}  // namespace qv
