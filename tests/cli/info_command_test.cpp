// `quatview info`: the report of a real sample (Box: 12 triangles, 24 vertices, a unit cube), its
// --json form read back with parse_json, the interaction levels of a generated sphere, and exit code 2
// with a one-line error for what does not load.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli/generate_command.h"
#include "cli/info_command.h"
#include "json/json_parse.h"

namespace qv {
namespace {

// The samples are in tests/data/khronos, found from this file's own path so
// the test needs no build setting; QUATVIEW_SAMPLES_DIR in the environment overrides it.
std::string samples_dir() {
  if (const char* dir = std::getenv("QUATVIEW_SAMPLES_DIR")) return dir;
  const std::string here = __FILE__;
  return here.substr(0, here.find_last_of('/')) + "/../data/khronos";
}

const std::string kBox = samples_dir() + "/Box/glTF-Binary/Box.glb";

int run(const std::vector<std::string>& args, std::string* out, std::string* err) {
  std::ostringstream out_stream, err_stream;
  const int code = run_info_command(args, out_stream, err_stream);
  *out = out_stream.str();
  *err = err_stream.str();
  return code;
}

TEST(InfoCommand, TextReportOfBox) {
  if (!std::ifstream(kBox)) GTEST_SKIP() << "no " << kBox;
  std::string out, err;
  ASSERT_EQ(run({kBox, "--levels"}, &out, &err), 0) << err;
  EXPECT_NE(out.find("triangles:    12\n"), std::string::npos) << out;
  EXPECT_NE(out.find("vertices:     24\n"), std::string::npos) << out;
  EXPECT_NE(out.find("meshes:       1\n"), std::string::npos) << out;
  EXPECT_NE(out.find("min (-0.5, -0.5, -0.5) max (0.5, 0.5, 0.5)"), std::string::npos) << out;
  EXPECT_NE(out.find("\ninteraction:  full mesh (12 triangles: few enough)\nbounds:"), std::string::npos) << out;
  EXPECT_TRUE(err.empty());
}

// A sphere of 300,000 triangles gets the three default levels (at most 1.5 times 200,000, 50,000 and 12,500).
TEST(InfoCommand, BigModelReportsItsInteractionLevels) {
  const std::string path = ::testing::TempDir() + "quatview_info_sphere.glb";
  std::ostringstream generated, generate_err;
  ASSERT_EQ(run_generate_command({"sphere", "--triangles", "300000", "-o", path}, generated, generate_err), 0)
      << generate_err.str();
  std::string out, err;
  ASSERT_EQ(run({path, "--levels"}, &out, &err), 0) << err;
  const std::size_t line = out.find("\ninteraction:  LOD ");
  ASSERT_NE(line, std::string::npos) << out;
  EXPECT_NE(out.find(" of the radius)\n", line), std::string::npos) << out;

  ASSERT_EQ(run({path, "--json", "--levels"}, &out, &err), 0) << err;
  const Expected<JsonValue> parsed = parse_json(out);
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message << "\n" << out;
  const JsonValue* interaction = parsed->find("interaction");
  ASSERT_TRUE(interaction && interaction->find("lod_triangles") && interaction->find("note")) << out;
  const std::vector<JsonValue>& triangles = interaction->find("lod_triangles")->array;
  ASSERT_EQ(triangles.size(), 3u) << out;
  EXPECT_GT(triangles[0].number, 0);
  EXPECT_LE(triangles[0].number, 300'000);
  EXPECT_GT(triangles[1].number, 0);
  EXPECT_LE(triangles[1].number, 75'000);
  EXPECT_LT(triangles[1].number, triangles[0].number);
  EXPECT_GT(triangles[2].number, 0);
  EXPECT_LE(triangles[2].number, 18'750);
  EXPECT_LT(triangles[2].number, triangles[1].number);
  EXPECT_EQ(interaction->find("note")->string.rfind("LOD ", 0), 0u) << out;
  std::remove(path.c_str());
}

// Without --levels nothing is simplified, whatever the size, and the interaction line says how to get them.
TEST(InfoCommand, LevelsAreBuiltOnlyWhenAskedFor) {
  if (!std::ifstream(kBox)) GTEST_SKIP() << "no " << kBox;
  std::string out, err;
  ASSERT_EQ(run({kBox}, &out, &err), 0) << err;
  EXPECT_NE(out.find("\ninteraction:  not built (quatview info --levels builds them)\nbounds:"), std::string::npos)
      << out;
  ASSERT_EQ(run({kBox, "--no-levels"}, &out, &err), 0) << err;
  EXPECT_NE(out.find("\ninteraction:  not built (quatview info --levels builds them)\n"), std::string::npos) << out;
  EXPECT_EQ(run({kBox, "--levels", "--no-levels"}, &out, &err), 2);
  EXPECT_NE(err.find("contradict"), std::string::npos) << err;
}

TEST(InfoCommand, JsonReportReadsBack) {
  if (!std::ifstream(kBox)) GTEST_SKIP() << "no " << kBox;
  std::string out, err;
  ASSERT_EQ(run({kBox, "--json", "--levels"}, &out, &err), 0) << err;
  const Expected<JsonValue> parsed = parse_json(out);
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message << "\n" << out;
  const JsonValue& root = *parsed;
  EXPECT_EQ(root.find("triangles")->number, 12);
  EXPECT_EQ(root.find("vertices")->number, 24);
  EXPECT_EQ(root.find("container")->string, "glb");
  EXPECT_EQ(root.find("drawn_scene")->number, 0);
  // The unit cube's bounding sphere has radius sqrt(3) / 2.
  EXPECT_NEAR(root.find("bounds")->find("radius")->number, std::sqrt(3.0) / 2.0, 1e-6);
  EXPECT_TRUE(root.find("warnings")->is_array());
  EXPECT_TRUE(root.find("extensions_required")->array.empty());
  const JsonValue* interaction = root.find("interaction");
  ASSERT_TRUE(interaction && interaction->find("lod_triangles")) << out;
  EXPECT_TRUE(interaction->find("lod_triangles")->array.empty());
  EXPECT_EQ(interaction->find("note")->string, "full mesh (12 triangles: few enough)");
}

TEST(InfoCommand, ExtensionsAreListedWithWhetherTheyAreRead) {
  const std::string draco = samples_dir() + "/Box/glTF-Draco/Box.gltf";
  if (!std::ifstream(draco)) GTEST_SKIP() << "no " << draco;
  std::string out, err;
  ASSERT_EQ(run({draco}, &out, &err), 0) << err;
  EXPECT_NE(out.find("extensions used:     \n  KHR_draco_mesh_compression: read, required\n"), std::string::npos)
      << out;
  EXPECT_NE(out.find("triangles:    12\n"), std::string::npos) << out;

  const std::string path = ::testing::TempDir() + "quatview_info_variants.gltf";
  std::ofstream(path) << "{\"asset\":{\"version\":\"2.0\"},\"extensionsUsed\":[\"KHR_materials_variants\"]}";
  ASSERT_EQ(run({path, "--json"}, &out, &err), 0) << err;
  const Expected<JsonValue> parsed = parse_json(out);
  ASSERT_TRUE(parsed.has_value()) << parsed.error().message;
  const JsonValue* extensions = parsed->find("extensions");
  ASSERT_TRUE(extensions && extensions->array.size() == 1) << out;
  EXPECT_EQ(extensions->array[0].find("name")->string, "KHR_materials_variants");
  EXPECT_FALSE(extensions->array[0].find("supported")->boolean);
  EXPECT_FALSE(extensions->array[0].find("required")->boolean);
}

TEST(InfoCommand, UnloadableModelExitsTwoWithTheError) {
  const std::string path = ::testing::TempDir() + "quatview_info_bad.gltf";
  std::ofstream(path) << "{\"asset\":{\"version\":\"2.0\"},\"extensionsRequired\":[\"KHR_texture_basisu\"]}";
  std::string out, err;
  EXPECT_EQ(run({path}, &out, &err), 2);
  EXPECT_EQ(err, "quatview info: " + path + ": requires KHR_texture_basisu, which quatview does not support\n");
  EXPECT_TRUE(out.empty());
}

TEST(InfoCommand, BadArgumentsExitTwoWithUsage) {
  std::string out, err;
  EXPECT_EQ(run({}, &out, &err), 2);
  EXPECT_NE(err.find("usage: quatview info MODEL [--json]"), std::string::npos);
  EXPECT_EQ(run({"a.glb", "--bogus"}, &out, &err), 2);
  EXPECT_NE(err.find("unknown option '--bogus'"), std::string::npos);
  EXPECT_EQ(run({"a.glb", "b.glb"}, &out, &err), 2);
}

}  // namespace
}  // namespace qv
