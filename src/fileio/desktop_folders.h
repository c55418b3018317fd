// desktop_folders.h: where a desktop keeps a program's files, by the XDG Base Directory and xdg-user-dirs
// specifications. Settings: $XDG_CONFIG_HOME/quatview (default ~/.config/quatview). Pictures: the user's
// pictures folder found as xdg-user-dir finds it (XDG_PICTURES_DIR in $XDG_CONFIG_HOME/user-dirs.dirs, a
// quoted "$HOME/..." or absolute path; else the variable XDG_PICTURES_DIR itself), else ~/Pictures, with
// /quatview appended. A relative XDG_CONFIG_HOME or XDG_PICTURES_DIR is ignored, as the specifications
// say. The environment is a lookup, so tests give their own; every path returned is absolute or "".
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include <sys/types.h>

#include "error/error.h"

namespace qv {

// getenv, or a test's table: returns nullptr for an unset variable.
using EnvironmentLookup = std::function<const char*(const char*)>;
EnvironmentLookup process_environment();

// $XDG_CONFIG_HOME, else $HOME/.config; "" without either.
std::string config_home(const EnvironmentLookup& env);
// config_home()/quatview: where the viewer keeps imgui.ini (its layout, panel choices, recent files).
std::string settings_folder(const EnvironmentLookup& env);
// The value user-dirs.dirs gives XDG_PICTURES_DIR (the last assignment, as the shell's `.` gives), with
// $HOME replaced by `home`; "" when it assigns none that is usable.
std::string pictures_dir_from_user_dirs(std::string_view user_dirs, const std::string& home);
// Where screenshots and recordings go by default: the pictures folder + "/quatview".
std::string default_pictures_folder(const EnvironmentLookup& env);

// `path` and each missing parent created with `mode` (before the umask). A cannot_write error naming
// the folder that could not be made, or an existing part that is not a folder.
Expected<void> make_folders(const std::string& path, mode_t mode);

}  // namespace qv
