// libFuzzer target over the readers of the settings folder, built with the fuzz preset and run by
// scripts/fuzz under ASan + UBSan: imgui.ini as the window reads it (ImGui's LoadIniSettingsFromMemory
// with the panels' handler, ui/panel_settings_ini.h) and user-dirs.dirs (fileio/desktop_folders.h).
// Beyond "no crash": what the panels keep from any file is valid (recent files and the F12/F9 folder
// absolute, at most kMaxRecentFiles); saving what was read and reading that back saves the same text
// (the file the window writes is always one it reads unchanged); a pictures folder is "" or an absolute
// path without a NUL or a line break.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <imgui.h>
#include <imgui_internal.h>

#include "fileio/desktop_folders.h"
#include "ui/panel_settings_ini.h"
#include "ui/recent_files.h"

namespace {

[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "broken invariant: %s: %s\n", what, detail.c_str());
  std::abort();
}

qv::PanelState g_state;
qv::AxisDemoSettings g_axis_demo;

// The text ImGui saves after reading `ini` into a cleared context and fresh panel state.
std::string read_and_save(const std::string& ini) {
  ImGui::ClearIniSettings();
  g_state = qv::PanelState{};
  g_axis_demo = qv::AxisDemoSettings{};
  ImGui::LoadIniSettingsFromMemory(ini.data(), ini.size());
  std::size_t size = 0;
  const char* saved = ImGui::SaveIniSettingsToMemory(&size);
  return std::string(saved, size);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool ready = [] {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    static qv::PanelSettingsBinding binding{&g_state, &g_axis_demo};
    qv::register_panel_settings_handler(&binding);
    return true;
  }();
  (void)ready;
  const std::string text(reinterpret_cast<const char*>(data), size);

  const std::string saved = read_and_save(text);
  if (g_state.model.recent.size() > qv::kMaxRecentFiles) broken("too many recent files", saved);
  for (const std::string& path : g_state.model.recent)
    if (path.empty() || path.front() != '/') broken("a recent file that is not absolute", path);
  if (!g_state.model.output_folder.empty() && g_state.model.output_folder.front() != '/')
    broken("an F12/F9 folder that is not absolute", g_state.model.output_folder);
  if (read_and_save(saved) != saved) broken("saving what was read is not a fixed point", saved);

  const std::string pictures = qv::pictures_dir_from_user_dirs(text, "/users/someone");
  if (!pictures.empty() && pictures.front() != '/') broken("a pictures folder that is not absolute", pictures);
  if (pictures.find('\0') != std::string::npos || pictures.find('\n') != std::string::npos)
    broken("a NUL or a line break in the pictures folder", pictures);
  return 0;
}
