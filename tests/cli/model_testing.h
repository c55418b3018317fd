// model_testing.h: what the tests of `quatview render --reference/--trace/--every/--turntable` and
// `quatview compare` share: the binary run in a fresh folder, a flick-and-spin script whose spin
// half-life is a parameter, and small file helpers.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "run_process.h"
#include "temp_folder.h"

namespace qv {

// `quatview ARGS` run in `folder` (relative paths are the folder's); stdout and stderr together.
inline ProcessRun quatview(const TempFolder& folder, const std::string& args) {
  return run_process("cd " + shell_quote(folder.path().string()) + " && exec " + QUATVIEW_BINARY + " " + args);
}

inline const std::string& bundled_model() {
  static const std::string path = shell_quote(QUATVIEW_BUNDLED_MODEL);
  return path;
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline int count_lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// A flick to the right at 250 px/s that spins, decaying with `half_life`, then the front view (key 1)
// once the spin is under way: the last picture is the front view whatever the spin did, the trajectory
// is not. 10 lines; the release is line 6, the first frame after it line 7 (t 0.5 s).
inline std::string flick_script(const std::string& half_life) {
  return "{\"t\":0,\"event\":\"size\",\"width\":160,\"height\":120}\n"
         "{\"t\":0,\"event\":\"set\",\"variant\":\"incremental\",\"spin\":true,\"half_life_s\":" +
         half_life +
         "}\n"
         "{\"t\":0,\"event\":\"press\",\"x\":80,\"y\":60}\n"
         "{\"t\":0.016,\"event\":\"move\",\"x\":84,\"y\":60}\n"
         "{\"t\":0.032,\"event\":\"move\",\"x\":88,\"y\":60}\n"
         "{\"t\":0.032,\"event\":\"release\",\"x\":88,\"y\":60}\n"
         "{\"t\":0.5,\"event\":\"frame\"}\n"
         "{\"t\":1,\"event\":\"frame\"}\n"
         "{\"t\":1,\"event\":\"key\",\"key\":\"1\"}\n"
         "{\"t\":2,\"event\":\"frame\"}\n";
}

}  // namespace qv
