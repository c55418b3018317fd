#include "cli/asset_paths.h"

#include <system_error>

#include "fileio/regular_file.h"

namespace qv {
namespace {

// The data folder relative to the binary's folder, from the install layout (GNUInstallDirs), so a
// relocated prefix (cmake --install --prefix, a .deb) still finds its assets.
constexpr const char* kDataFromBin = QUATVIEW_DATA_FROM_BIN;
constexpr const char* kBundledModel = "quatview_plane.glb";

}  // namespace

std::filesystem::path bundled_model_path_for(const std::filesystem::path& exe) {
  namespace fs = std::filesystem;
  const fs::path bin = exe.parent_path();
  const fs::path installed = (bin / kDataFromBin / kBundledModel).lexically_normal();
  const fs::path build_tree = bin / "share" / "quatview" / kBundledModel;
  // Choosing a candidate only: the loader opens the chosen one and checks it on its descriptor.
  if (names_regular_file(installed.string())) return installed;
  if (names_regular_file(build_tree.string())) return build_tree;
  return installed;
}

std::string bundled_model_path() {
  std::error_code ec;
  // The real file behind any symlink (a /usr/local/bin link to an installed copy finds that copy's data).
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return bundled_model_path_for(exe).string();
}

}  // namespace qv
