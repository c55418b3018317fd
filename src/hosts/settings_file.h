// settings_file.h: the window's imgui.ini (ImGui's window layout and the panels' choices,
// ui/panel_settings_ini.h), kept in the settings folder (fileio/desktop_folders.h) and read and written by
// quatview, not by ImGui (io.IniFilename stays null): read once before the first frame through the
// bounded reader (a regular file of at most 1 MiB; a FIFO, a device or a link to one is refused at once,
// never waited on), written through the atomic writer when ImGui asks (a few seconds after a change) and
// at exit. A settings file that cannot be read or written costs the settings, not the session: one line
// on stderr, the default panels, and no further attempt to write it.
#pragma once

#include <ostream>
#include <string>

#include "fileio/desktop_folders.h"

namespace qv {

class SettingsFile {
 public:
  // `path`: the file; "" keeps no settings.
  explicit SettingsFile(std::string path) : path_(std::move(path)) {}
  // settings_folder(env)/imgui.ini, or "" without a home folder.
  static std::string default_path(const EnvironmentLookup& env);
  const std::string& path() const { return path_; }

  // Makes the folder (mode 0700, as the XDG specification asks) and hands the file to ImGui. Call with
  // the ImGui context made and the panels' settings handler registered, before the first NewFrame.
  void load(std::ostream& err);
  // Writes the settings when ImGui asks for it (io.WantSaveIniSettings).
  void save_if_wanted(std::ostream& err);
  // Writes the settings now (at exit, before the ImGui context goes).
  void save(std::ostream& err);

 private:
  std::string path_;
  bool kept_ = true;  // false after a refusal: the file is left alone from then on
};

}  // namespace qv
