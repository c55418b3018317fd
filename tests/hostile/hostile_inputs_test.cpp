// hostile_inputs_test.cpp: quatview fed hostile input: event scripts that are not regular files, huge or
// endless; render sizes past the cap; models whose work would grow faster than their size; symlinks out of
// the model's folder; nonsense glTF integers. Each run has a timeout, and peak memory comes from wait4.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "hostile_cli.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

// --- Bounded reads: event scripts ---

TEST_F(Hostile, ScriptsThatAreNotRegularFilesAreRefusedAtOnce) {
  const std::string fifo = file("pipe.jsonl");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(file("folder.jsonl"));
  const struct {
    std::string path, message;
  } cases[] = {{fifo, "FIFO"}, {"/dev/zero", "character device"}, {file("folder.jsonl"), "directory"}};
  for (const auto& c : cases) {
    const ProcessRun r = quatview("render " + q(kModel) + " -o " + q(file("out.png")) + " --script " + q(c.path), 20);
    EXPECT_FALSE(r.timed_out) << c.path;
    EXPECT_EQ(r.exit_code, 2) << c.path << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << r.output;
    EXPECT_EQ(line_count(r.output), 1) << r.output;
    if (!kSanitized) {
      EXPECT_LT(r.max_rss_kib, 512 * 1024) << c.path;
    }
  }
  EXPECT_FALSE(fs::exists(file("out.png")));
}

TEST_F(Hostile, AHugeSparseScriptIsRefusedBeforeItIsRead) {
  const std::string script = file("huge.jsonl");
  { std::ofstream touch(script); }
  fs::resize_file(script, 1ull << 30);  // 1 GiB of holes: costs no disk
  const ProcessRun r = quatview("render " + q(kModel) + " -o " + q(file("out.png")) + " --script " + q(script), 20);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "is larger than 67108864 bytes")) << r.output;
  EXPECT_LT(r.seconds, 10.0);
  if (!kSanitized) {
    EXPECT_LT(r.max_rss_kib, 256 * 1024);
  }
}

TEST_F(Hostile, TooManyEventsAndOverlongLinesAreRefusedWithinBoundedMemory) {
  const std::string many = file("many.jsonl");
  {
    std::ofstream out(many);
    const std::string line = "{\"t\":0,\"event\":\"frame\"}\n";
    for (int i = 0; i < 1000001; ++i) out << line;
  }
  const ProcessRun r = quatview("render " + q(kModel) + " -o " + q(file("out.png")) + " --script " + q(many), 60);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "line 1000001: more than 1000000 events")) << r.output;
  if (!kSanitized) {
    EXPECT_LT(r.max_rss_kib, 512 * 1024);
  }

  const std::string long_line = file("long.jsonl");
  write_text(long_line, "{\"t\":0,\"event\":\"frame\"}\n{\"t\":0,\"event\":\"frame\",\"x\":\"" +
                            std::string(1 << 20, 'a') + "\"}\n");
  const ProcessRun l = quatview("render " + q(kModel) + " -o " + q(file("out.png")) + " --script " + q(long_line));
  EXPECT_EQ(l.exit_code, 2) << l.output;
  EXPECT_TRUE(contains(l.output, "line 2 is longer than 65536 bytes")) << l.output;
}

TEST_F(Hostile, RenderSizeIsCappedForTheFlagAndForScriptSizeLines) {
  const std::string script = file("size.jsonl");
  write_text(script, "{\"t\":0,\"event\":\"frame\"}\n{\"t\":0,\"event\":\"size\",\"width\":16384,\"height\":16384}\n");
  const ProcessRun s = quatview("render " + q(kModel) + " -o " + q(file("out.png")) + " --script " + q(script), 30);
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_TRUE(contains(s.output, "line 2: 16384x16384 is over the render-size cap")) << s.output;
  EXPECT_TRUE(contains(s.output, "67108864 pixels")) << s.output;
  if (!kSanitized) {
    EXPECT_LT(s.max_rss_kib, 512 * 1024);
  }
  for (const char* size : {"65536x65536", "16384x8192", "0x10"}) {
    const ProcessRun r = quatview("render " + q(kModel) + " -o " + q(file("out.png")) + " --size " + size);
    EXPECT_EQ(r.exit_code, 2) << size << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "at most 16384 per side and 67108864 pixels")) << r.output;
  }
  // The largest square the cap allows still renders.
  EXPECT_EQ(quatview("render " + q(kModel) + " -o " + q(file("big.png")) + " --size 8192x8192", 120).exit_code, 0);
  EXPECT_FALSE(fs::exists(file("out.png")));
}

// --- Work grows linearly ---

TEST_F(Hostile, InfoOnTwoHundredThousandPrimitivesFinishes) {
  std::string mesh = "{\"primitives\":[";
  for (int i = 0; i < 200000; ++i) mesh += std::string(i ? "," : "") + "{\"attributes\":{\"POSITION\":0}}";
  mesh += "]}";
  write_text(file("many.gltf"), triangle_gltf(mesh));
  const ProcessRun r = quatview("info " + q(file("many.gltf")) + " --json", 60);  // was 95 s
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 0) << r.output.substr(0, 500);
  EXPECT_TRUE(contains(r.output, "\"drawn_primitives\": 200000")) << r.output.substr(0, 500);
  RecordProperty("seconds", std::to_string(r.seconds));
}

TEST_F(Hostile, AMillionNodesInstancingOneTriangleRenderOrAreRefusedQuickly) {
  std::string nodes, roots;
  for (int i = 0; i < 1000000; ++i) {
    nodes += std::string(i ? "," : "") + "{\"mesh\":0,\"translation\":[" + std::to_string(i % 1000) + "," +
             std::to_string(i / 1000) + ",0]}";
    roots += std::string(i ? "," : "") + std::to_string(i);
  }
  std::string doc = triangle_gltf();
  const std::string scene = "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}]";
  doc.replace(doc.find(scene), scene.size(), "\"scenes\":[{\"nodes\":[" + roots + "]}],\"nodes\":[" + nodes + "]");
  write_text(file("million.gltf"), doc);
  const ProcessRun r = quatview("render " + q(file("million.gltf")) + " --size 64x64 -o " + q(file("m.png")), 120);
  EXPECT_FALSE(r.timed_out) << "was minutes";
  EXPECT_EQ(r.exit_code, 0) << r.output;
  RecordProperty("seconds", std::to_string(r.seconds));
}

// --- Reads stay inside the model's folder ---

TEST_F(Hostile, ASymlinkLeavingTheModelFolderIsRefused) {
  fs::create_directory(file("model"));
  fs::create_directory(file("elsewhere"));
  write_text(file("elsewhere/secret.bin"), std::string(36, '\0'));
  fs::create_symlink(file("elsewhere/secret.bin"), file("model/absolute.bin"));
  fs::create_symlink("../elsewhere/secret.bin", file("model/relative.bin"));
  for (const char* link : {"absolute.bin", "relative.bin", "../elsewhere/secret.bin"}) {
    std::string doc = triangle_gltf();
    const std::string buffer = kTriangleBuffer;
    doc.replace(doc.find(buffer), buffer.size(), std::string("{\"byteLength\":36,\"uri\":\"") + link + "\"}");
    write_text(file("model/scene.gltf"), doc);
    const ProcessRun r = quatview("info " + q(file("model/scene.gltf")));
    EXPECT_EQ(r.exit_code, 2) << link << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "leaves the model's folder")) << r.output;
  }
}

// --- glTF integers checked before tinygltf ---

TEST_F(Hostile, NonsenseIntegersAreRefusedNamingTheJsonPath) {
  const std::string view = "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}]";
  const struct {
    std::string document, message;
  } cases[] = {
      {[&] {
         std::string d = triangle_gltf();
         d.replace(d.find(view), view.size(), "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":-16,\"byteLength\":36}]");
         return d;
       }(),
       "bufferViews[0].byteOffset is -16; it must be a whole number from 0 to 9007199254740991"},
      {[&] {
         std::string d = triangle_gltf();
         d.replace(d.find(view), view.size(),
                   "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":18446744073709551616,\"byteLength\":36}]");
         return d;
       }(),
       "bufferViews[0].byteOffset is 1.8446744073709552e+19"},
      {triangle_gltf(R"({"primitives":[{"attributes":{"POSITION":0}}]})", R"({"mesh":0.5})"), "nodes[0].mesh is 0.5"},
      {triangle_gltf(R"({"primitives":[{"attributes":{"POSITION":0}}]})", R"({"mesh":-1})"), "nodes[0].mesh is -1"},
      {triangle_gltf(R"({"primitives":[{"attributes":{"POSITION":0}}]})", R"({"mesh":"0"})"),
       "nodes[0].mesh is string, not a number"},
      {triangle_gltf(R"({"primitives":[]})"),
       "meshes[0].primitives is empty; glTF requires at least one primitive per mesh (minItems: 1)"},
      {triangle_gltf(R"({"primitives":[{"attributes":{"POSITION":0},"mode":4.5}]})"),
       "meshes[0].primitives[0].mode is 4.5"},
  };
  for (const auto& c : cases) {
    write_text(file("bad.gltf"), c.document);
    const ProcessRun r = quatview("info " + q(file("bad.gltf")));
    EXPECT_EQ(r.exit_code, 2) << c.message << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << r.output;
    EXPECT_EQ(line_count(r.output), 1) << r.output;
  }
}

TEST_F(Hostile, CountsArePrintedUnsigned) {
  const std::string sparse =
      R"(,"sparse":{"count":2147483648,"indices":{"bufferView":0,"componentType":5125},"values":{"bufferView":0}})";
  std::string doc = triangle_gltf();
  const std::string accessor = kTriangleAccessor;
  std::string with_sparse = accessor;
  with_sparse.insert(with_sparse.size() - 1, sparse);
  doc.replace(doc.find(accessor), accessor.size(), with_sparse);
  write_text(file("sparse.gltf"), doc);
  const ProcessRun r = quatview("info " + q(file("sparse.gltf")));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "accessors[0].sparse.count is 2147483648")) << r.output;
  EXPECT_FALSE(contains(r.output, "-2147483648")) << r.output;
}

TEST_F(Hostile, AModelOverTheByteCapIsRefusedFromItsSizeAlone) {
  const std::string model = file("huge.glb");
  { std::ofstream touch(model); }
  fs::resize_file(model, (2ull << 30) + 1);  // one byte over the 2 GiB cap, all holes
  const ProcessRun r = quatview("info " + q(model), 20);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "is 2147483649 bytes, over the 2147483648-byte cap")) << r.output;
  if (!kSanitized) {
    EXPECT_LT(r.max_rss_kib, 256 * 1024);
  }
}

}  // namespace
}  // namespace qv
