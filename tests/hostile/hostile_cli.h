// hostile_cli.h: what the hostile command-line tests share: the binary run with a timeout, shell quoting, a
// one-triangle .gltf to vary, and the Hostile fixture (a temporary folder, a private copy of the bundled
// model). Files and text are checked with hostile_files.h.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hostile_files.h"
#include "run_process.h"
#include "temp_folder.h"

namespace qv {

inline const std::string& kBin = kQuatview;
// Under ASan the shadow memory inflates RSS and virtual size: memory bounds are checked in plain builds.
#if QUATVIEW_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
inline const std::string& kModel = kBundledModel;

inline ProcessRun quatview(const std::string& arguments, double timeout_s = 60.0) {
  return run_process("exec " + shell_quote(kBin) + " " + arguments, timeout_s);
}

inline std::string q(const std::string& word) { return shell_quote(word); }

// One triangle in a data URI: positions (0,0,0), (1,0,0), (0,1,0) as float32.
inline const char* const kTriangleBuffer =
    R"({"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"})";
inline const char* const kTriangleAccessor =
    R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})";

// A .gltf of one triangle with `mesh_json` as its only mesh and `extra` spliced into the root.
inline std::string triangle_gltf(const std::string& mesh_json = R"({"primitives":[{"attributes":{"POSITION":0}}]})",
                                 const std::string& node_json = R"({"mesh":0})", const std::string& extra = "") {
  return std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)") + node_json +
         R"(],"meshes":[)" + mesh_json + R"(],"buffers":[)" + kTriangleBuffer +
         R"(],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[)" + kTriangleAccessor + "]" + extra + "}";
}

class Hostile : public ::testing::Test {
 protected:
  TempFolder folder_;
  std::string file(const std::string& name) const { return folder_.file(name); }
  // A private copy of the bundled model, so a test that fails cannot damage the real one.
  std::string model_copy() const {
    const std::string path = file("model.glb");
    std::filesystem::copy_file(kModel, path, std::filesystem::copy_options::overwrite_existing);
    return path;
  }
};

}  // namespace qv
