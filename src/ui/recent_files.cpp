#include "ui/recent_files.h"

#include <algorithm>
#include <filesystem>

namespace qv {

std::string absolute_file_path(const std::string& path) {
  if (path.empty()) return path;
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(path, error);
  return error ? path : absolute.lexically_normal().string();
}

void add_recent_file(std::vector<std::string>& recent, const std::string& path, std::size_t max_count) {
  if (path.empty()) return;
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > max_count) recent.resize(max_count);
}

}  // namespace qv
