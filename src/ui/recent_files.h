// recent_files.h: the Model panel's list of recently opened files, newest first, without duplicates
// (the same path opened again moves to the front), each absolute, so that an entry opens the same file
// from wherever the viewer starts. Stored in imgui.ini by panel_settings_ini.h.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace qv {

inline constexpr std::size_t kMaxRecentFiles = 8;

// Puts path first; drops the oldest beyond max_count. An empty path changes nothing.
// `path` made absolute against the current folder and lexically normal ("" stays "").
std::string absolute_file_path(const std::string& path);

void add_recent_file(std::vector<std::string>& recent, const std::string& path,
                     std::size_t max_count = kMaxRecentFiles);

}  // namespace qv
