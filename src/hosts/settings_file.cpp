#include "hosts/settings_file.h"

#include <cerrno>
#include <cstring>

#include <imgui.h>

#include "fileio/atomic_file.h"
#include "fileio/regular_file.h"
#include "text/printable.h"

namespace qv {
namespace {

constexpr std::uint64_t kMaxSettingsBytes = 1 << 20;

std::string folder_of(const std::string& path) { return path.substr(0, path.find_last_of('/')); }

}  // namespace

std::string SettingsFile::default_path(const EnvironmentLookup& env) {
  const std::string folder = settings_folder(env);
  return folder.empty() ? std::string() : folder + "/imgui.ini";
}

void SettingsFile::load(std::ostream& err) {
  if (path_.empty()) {
    kept_ = false;
    err << "quatview: no home folder (HOME and XDG_CONFIG_HOME are unset): the panels' settings are not kept\n";
    return;
  }
  if (Expected<void> made = make_folders(folder_of(path_), 0700); !made) {
    kept_ = false;
    err << "quatview: " << printable(made.error().message, 1024) << "; the panels' settings are not kept\n";
    return;
  }
  const Expected<std::string> text = read_bounded_file(path_, kMaxSettingsBytes);
  if (text) {
    ImGui::LoadIniSettingsFromMemory(text->data(), text->size());
    return;
  }
  if (text.error().message.find(std::strerror(ENOENT)) != std::string::npos) return;  // the first run
  kept_ = false;
  err << "quatview: settings file " << quoted_printable(path_) << " " << printable(text.error().message, 512)
      << ": the default panels, and the file is left as it is\n";
}

void SettingsFile::save_if_wanted(std::ostream& err) {
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantSaveIniSettings) return;
  io.WantSaveIniSettings = false;
  save(err);
}

void SettingsFile::save(std::ostream& err) {
  if (!kept_) return;
  std::size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  if (Expected<void> written = write_file_atomically(path_, std::string_view(text, size), "the settings file");
      !written) {
    kept_ = false;
    err << "quatview: " << printable(written.error().message, 1024) << "\n";
  }
}

}  // namespace qv
