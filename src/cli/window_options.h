// window_options.h: `quatview [MODEL] [options]`, the window's command line: parsed into WindowOptions
// (hosts/window_session.h), and its outputs checked before a window opens.
#pragma once

#include <string>
#include <vector>

#include "error/error.h"
#include "hosts/window_session.h"

namespace qv {

struct WindowCommand {
  WindowOptions options;
  bool help = false;     // --help: print window_usage() and exit 0
  bool version = false;  // --version: print version_line() and exit 0
};

// Parses `quatview [MODEL] [--size WxH] ...` (the arguments after the program's name), or a bad_input
// error: one sentence to print after "quatview: ", exit 2.
Expected<WindowCommand> parse_window_options(const std::vector<std::string>& args);

// `quatview --help`.
std::string window_usage();

// `quatview --version`: "quatview 0.1.0\n", the project's one version (that of the man page and of the
// installed libraries and their CMake and pkg-config packages).
std::string version_line();

// Refuses, before a window opens, an output that is the model, the settings file (hosts/settings_file.h,
// which is read and written too) or another output (bad_input, exit 2), or that cannot be a regular file
// (cannot_write, exit 3). The message names the option.
Expected<void> check_window_outputs(const WindowOptions& options, const std::string& model,
                                    const std::string& settings_path);

}  // namespace qv
