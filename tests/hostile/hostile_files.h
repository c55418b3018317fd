// hostile_files.h: what the hostile tests check files and output with: the binary and model under test,
// text searches, whole-file reads and writes, and the names in a folder (a refused or failed write must
// leave no temporary behind).
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace qv {

inline const std::string kQuatview = QUATVIEW_BINARY;
inline const std::string kBundledModel = QUATVIEW_BUNDLED_MODEL;

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

inline int line_count(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::set<std::string> names_in(const std::filesystem::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

}  // namespace qv
