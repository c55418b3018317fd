// hostile_cli_test.cpp: quatview run the way a careless user or an attacker runs it. Each case states
// what must hold: exit code, one clear line, files hashed before and after where data could be lost,
// and time and memory bounded (every run has a timeout; peak memory comes from wait4).
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "run_process.h"
#include "temp_folder.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

const std::string k_bin = QUATVIEW_BINARY;
// Under ASan the shadow memory inflates RSS and virtual size: memory bounds are checked in plain builds.
#if QUATVIEW_SANITIZED
constexpr bool k_sanitized = true;
#else
constexpr bool k_sanitized = false;
#endif
const std::string k_model = QUATVIEW_BUNDLED_MODEL;

ProcessRun quatview(const std::string& arguments, double timeout_s = 60.0) {
  return run_process("exec " + shell_quote(k_bin) + " " + arguments, timeout_s);
}

std::string q(const std::string& word) { return shell_quote(word); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

int line_count(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Names in a folder: a refused or failed write must leave no temporary behind.
std::set<std::string> names_in(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

// One triangle in a data URI: positions (0,0,0), (1,0,0), (0,1,0) as float32.
const char* k_triangle_buffer =
    R"({"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"})";
const char* k_triangle_accessor =
    R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]})";

// A .gltf of one triangle with `mesh_json` as its only mesh and `extra` spliced into the root.
std::string triangle_gltf(const std::string& mesh_json = R"({"primitives":[{"attributes":{"POSITION":0}}]})",
                          const std::string& node_json = R"({"mesh":0})", const std::string& extra = "") {
  return std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)") + node_json +
         R"(],"meshes":[)" + mesh_json + R"(],"buffers":[)" + k_triangle_buffer +
         R"(],"bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[)" + k_triangle_accessor + "]" + extra + "}";
}

class Hostile : public ::testing::Test {
 protected:
  TempFolder folder_;
  std::string file(const std::string& name) const { return folder_.file(name); }
  // A private copy of the bundled model, so a test that fails cannot damage the real one.
  std::string model_copy() const {
    const std::string path = file("model.glb");
    fs::copy_file(k_model, path, fs::copy_options::overwrite_existing);
    return path;
  }
};

// --- Nothing lost: outputs that are inputs ---

TEST_F(Hostile, RenderOntoItsOwnModelIsRefusedAndTheModelKept) {
  const std::string model = model_copy();
  const std::string before = file_sha256(model);
  const ProcessRun r = quatview("render " + q(model) + " -o " + q(model) + " --size 32x32");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "same file as the model")) << r.output;
  EXPECT_EQ(file_sha256(model), before);
}

TEST_F(Hostile, EveryOutputThatIsAnInputOrAnotherOutputIsRefused) {
  const std::string model = model_copy();
  const std::string script = file("events.jsonl");
  write_text(script, "{\"t\":0,\"event\":\"frame\"}\n");
  const std::string state = file("state.json");
  write_text(state, "{}\n");
  fs::create_hard_link(model, file("hard.glb"));
  fs::create_symlink(model, file("soft.glb"));
  const std::string png = file("out.png");
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"--state-out " + q(model), "--state-out"},
      {"--script " + q(script) + " -o " + q(script), "same file as --script"},
      {"-o " + q(state) + " --state-out " + q(state), "same file as -o"},
      {"-o " + q(png) + " --state-out " + q(folder_.path().string() + "/./out.png"), "same file as -o"},
      {"-o " + q(file("hard.glb")), "same file as the model"},
      {"-o " + q(file("soft.glb")), "same file as the model"},
  };
  const std::string hashes[] = {file_sha256(model), file_sha256(script), file_sha256(state)};
  for (const auto& c : cases) {
    std::string arguments = c.arguments;
    if (!contains(arguments, "-o ")) arguments += " -o " + q(png);
    const ProcessRun r = quatview("render " + q(model) + " " + arguments + " --size 32x32");
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << arguments << "\n" << r.output;
    EXPECT_EQ(file_sha256(model), hashes[0]) << arguments;
    EXPECT_EQ(file_sha256(script), hashes[1]) << arguments;
    EXPECT_EQ(file_sha256(state), hashes[2]) << arguments;
    EXPECT_FALSE(fs::exists(png)) << arguments;
  }
}

// --- Nothing destroyed: outputs that are not regular files ---

TEST_F(Hostile, NonRegularOutputsAreRefusedAndLeftInPlace) {
  const std::string fifo = file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(file("folder"));
  fs::create_symlink(fifo, file("link-to-pipe"));
  fs::create_symlink("/dev/null", file("link-to-null"));
  fs::create_symlink(file("nowhere"), file("dangling"));
  for (const std::string& out :
       {std::string("/dev/null"), fifo, file("folder"), file("link-to-pipe"), file("link-to-null"), file("dangling")}) {
    for (const std::string& command :
         {"render " + q(k_model) + " --size 32x32 -o " + q(out),
          "render " + q(k_model) + " --size 32x32 -o " + q(file("ok.png")) + " --state-out " + q(out)}) {
      const ProcessRun r = quatview(command, 20);
      EXPECT_FALSE(r.timed_out) << command;
      EXPECT_EQ(r.exit_code, 3) << command << "\n" << r.output;
      EXPECT_TRUE(contains(r.output, "not a regular file") || contains(r.output, "symbolic link to nothing"))
          << command << "\n"
          << r.output;
      EXPECT_EQ(line_count(r.output), 1) << r.output;
    }
  }
  // generate wants a .glb name: a FIFO and a folder so named.
  ASSERT_EQ(::mkfifo(file("pipe.glb").c_str(), 0600), 0);
  fs::create_directory(file("folder.glb"));
  for (const char* out : {"pipe.glb", "folder.glb"}) {
    const ProcessRun r = quatview("generate aircraft -o " + q(file(out)), 20);
    EXPECT_FALSE(r.timed_out) << out;
    EXPECT_EQ(r.exit_code, 3) << out << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "not a regular file")) << r.output;
  }
  EXPECT_TRUE(fs::is_fifo(file("pipe.glb")));
  EXPECT_TRUE(fs::is_directory(file("folder.glb")));
  struct stat info {};
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode)) << "/dev/null was replaced";
  ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  for (const char* link : {"link-to-pipe", "link-to-null", "dangling"}) {
    ASSERT_EQ(::lstat(file(link).c_str(), &info), 0) << link;
    EXPECT_TRUE(S_ISLNK(info.st_mode)) << link;
  }
  EXPECT_TRUE(fs::is_directory(file("folder")));
  EXPECT_TRUE(fs::is_empty(file("folder")));
  EXPECT_FALSE(fs::exists(file("ok.png")));
}

TEST_F(Hostile, ASymlinkToARegularFileStaysALinkAndItsTargetIsReplaced) {
  ASSERT_EQ(quatview("render " + q(k_model) + " --size 16x16 -o " + q(file("real.png"))).exit_code, 0);
  fs::create_symlink(file("real.png"), file("link.png"));
  const ProcessRun r = quatview("render " + q(k_model) + " --size 20x10 -o " + q(file("link.png")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(file("link.png")));
  const Expected<Image> image = read_png(file("real.png"));
  ASSERT_TRUE(image.has_value()) << image.error().message;
  EXPECT_EQ(image->width, 20);
}

// --- Nothing half-written: failed, killed and parallel writes ---

TEST_F(Hostile, AFailedRenderLeavesTheExistingPngAsItWas) {
  const std::string png = file("out.png");
  ASSERT_EQ(quatview("render " + q(k_model) + " --size 64x64 -o " + q(png)).exit_code, 0);
  const std::string before = file_sha256(png);
  write_text(file("broken.gltf"), "{\"asset\":{\"version\":\"2.0\"},\"meshes\":[{\"primitives\":[]}]}");
  const ProcessRun broken = quatview("render " + q(file("broken.gltf")) + " -o " + q(png));
  EXPECT_EQ(broken.exit_code, 2) << broken.output;
  EXPECT_EQ(file_sha256(png), before);
  EXPECT_EQ(names_in(folder_.path()), (std::set<std::string>{"out.png", "broken.gltf"}));
}

// RLIMIT_FSIZE makes every write past 8 KiB fail with EFBIG (SIGXFSZ ignored): a real write failure
// in the middle of the file, as a full disk gives.
TEST_F(Hostile, AWriteThatFailsMidwayLeavesTheOldFileAndNoTemporary) {
  const std::string png = file("out.png"), glb = file("sphere.glb"), state = file("state.json");
  ASSERT_EQ(quatview("render " + q(k_model) + " --size 32x32 -o " + q(png)).exit_code, 0);
  ASSERT_EQ(quatview("generate aircraft -o " + q(glb)).exit_code, 0);
  write_text(state, "{\"old\":true}\n");
  const std::set<std::string> names = names_in(folder_.path());
  const std::string hashes[] = {file_sha256(png), file_sha256(glb), file_sha256(state)};
  auto limited = [&](const std::string& arguments) {
    return run_process("trap '' XFSZ; ulimit -f 16; exec " + shell_quote(k_bin) + " " + arguments, 60);
  };
  const ProcessRun big_png = limited("render " + q(k_model) + " --size 512x512 -o " + q(png));
  EXPECT_EQ(big_png.exit_code, 3) << big_png.output;
  EXPECT_TRUE(contains(big_png.output, "File too large")) << big_png.output;
  const ProcessRun big_glb = limited("generate sphere --triangles 20000 -o " + q(glb));
  EXPECT_EQ(big_glb.exit_code, 3) << big_glb.output;
  // STATE.json is written inside the render; its failure is an output that could not be written, the
  // file kept.
  const ProcessRun state_run =
      run_process("trap '' XFSZ; ulimit -f 1; exec " + shell_quote(k_bin) + " render " + q(k_model) +
                      " --size 8x8 -o " + q(file("small.png")) + " --state-out " + q(state),
                  60);
  EXPECT_EQ(state_run.exit_code, 3) << state_run.output;
  EXPECT_EQ(file_sha256(png), hashes[0]);
  EXPECT_EQ(file_sha256(glb), hashes[1]);
  EXPECT_EQ(file_sha256(state), hashes[2]);
  EXPECT_EQ(names_in(folder_.path()), names);
}

// A writer killed at any moment leaves the old file or the complete new one. SIGTERM also removes the
// temporary; SIGKILL cannot be caught, so its temporary may stay (hidden, beside the target).
TEST_F(Hostile, AKilledWriterLeavesTheOldFileOrTheCompleteNewOne) {
  const std::string glb = file("sphere.glb");
  ASSERT_EQ(quatview("generate sphere --triangles 1000000 -o " + q(file("reference.glb"))).exit_code, 0);
  const std::string complete = file_sha256(file("reference.glb"));
  ASSERT_EQ(quatview("generate aircraft -o " + q(glb)).exit_code, 0);
  const std::string old = file_sha256(glb);
  int replaced = 0, kept = 0;
  for (int i = 0; i < 12; ++i) {
    const int delay_ms = 20 + 40 * i;
    const char* signal = i % 2 ? "TERM" : "KILL";
    const std::string line = shell_quote(k_bin) + " generate sphere --triangles 1000000 -o " + q(glb) +
                             " >/dev/null 2>&1 & pid=$!; sleep " + std::to_string(delay_ms / 1000.0) + "; kill -" +
                             signal + " $pid 2>/dev/null; wait $pid; true";
    run_process("exec sh -c " + shell_quote(line), 60);
    const std::string now = file_sha256(glb);
    EXPECT_TRUE(now == old || now == complete) << "after " << delay_ms << " ms and SIG" << signal;
    (now == complete ? replaced : kept)++;
    if (i % 2) {  // SIGTERM: no temporary left behind
      for (const std::string& name : names_in(folder_.path()))
        EXPECT_FALSE(contains(name, ".tmp-") && contains(name, "sphere.glb") && i % 2) << name << " after SIGTERM";
    }
    for (const std::string& name : names_in(folder_.path()))
      if (contains(name, ".tmp-")) fs::remove(file(name));
  }
  RecordProperty("kept", kept);
  RecordProperty("replaced", replaced);
}

TEST_F(Hostile, ParallelRendersToOnePathEachLeaveACompleteFile) {
  const std::string png = file("shared.png");
  std::string line;
  for (int i = 0; i < 8; ++i) {
    const std::string size = std::to_string(40 + 8 * i) + "x" + std::to_string(30 + 2 * i);
    line += "(" + shell_quote(k_bin) + " render " + q(k_model) + " --size " + size + " -o " + q(png) +
            " >/dev/null 2>&1; echo $? > " + q(file("code" + std::to_string(i))) + ") & ";
  }
  const ProcessRun r = run_process("exec sh -c " + shell_quote(line + "wait"), 120);
  ASSERT_FALSE(r.timed_out);
  for (int i = 0; i < 8; ++i) {
    std::ifstream in(file("code" + std::to_string(i)));
    int code = -1;
    in >> code;
    EXPECT_EQ(code, 0) << "writer " << i;
  }
  const Expected<Image> image = read_png(png);
  ASSERT_TRUE(image.has_value())
      << image.error().message;  // a mix of two writers' bytes does not decode (the IEND check)
  const int i = (image->width - 40) / 8;
  ASSERT_GE(i, 0);
  ASSERT_LT(i, 8);
  EXPECT_EQ(image->height, 30 + 2 * i);
  // Byte for byte the file that writer makes alone.
  ASSERT_EQ(quatview("render " + q(k_model) + " --size " + std::to_string(image->width) + "x" +
                     std::to_string(image->height) + " -o " + q(file("alone.png")))
                .exit_code,
            0);
  EXPECT_EQ(file_sha256(png), file_sha256(file("alone.png")));
  for (const std::string& name : names_in(folder_.path())) EXPECT_FALSE(contains(name, ".tmp-")) << name;
}

// --- Bounded reads: event scripts ---

TEST_F(Hostile, ScriptsThatAreNotRegularFilesAreRefusedAtOnce) {
  const std::string fifo = file("pipe.jsonl");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directory(file("folder.jsonl"));
  const struct {
    std::string path, message;
  } cases[] = {{fifo, "FIFO"}, {"/dev/zero", "character device"}, {file("folder.jsonl"), "directory"}};
  for (const auto& c : cases) {
    const ProcessRun r = quatview("render " + q(k_model) + " -o " + q(file("out.png")) + " --script " + q(c.path), 20);
    EXPECT_FALSE(r.timed_out) << c.path;
    EXPECT_EQ(r.exit_code, 2) << c.path << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << r.output;
    EXPECT_EQ(line_count(r.output), 1) << r.output;
    if (!k_sanitized) {
      EXPECT_LT(r.max_rss_kib, 512 * 1024) << c.path;
    }
  }
  EXPECT_FALSE(fs::exists(file("out.png")));
}

TEST_F(Hostile, AHugeSparseScriptIsRefusedBeforeItIsRead) {
  const std::string script = file("huge.jsonl");
  { std::ofstream touch(script); }
  fs::resize_file(script, 1ull << 30);  // 1 GiB of holes: costs no disk
  const ProcessRun r = quatview("render " + q(k_model) + " -o " + q(file("out.png")) + " --script " + q(script), 20);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "is larger than 67108864 bytes")) << r.output;
  EXPECT_LT(r.seconds, 10.0);
  if (!k_sanitized) {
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
  const ProcessRun r = quatview("render " + q(k_model) + " -o " + q(file("out.png")) + " --script " + q(many), 60);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "line 1000001: more than 1000000 events")) << r.output;
  if (!k_sanitized) {
    EXPECT_LT(r.max_rss_kib, 512 * 1024);
  }

  const std::string long_line = file("long.jsonl");
  write_text(long_line, "{\"t\":0,\"event\":\"frame\"}\n{\"t\":0,\"event\":\"frame\",\"x\":\"" +
                            std::string(1 << 20, 'a') + "\"}\n");
  const ProcessRun l = quatview("render " + q(k_model) + " -o " + q(file("out.png")) + " --script " + q(long_line));
  EXPECT_EQ(l.exit_code, 2) << l.output;
  EXPECT_TRUE(contains(l.output, "line 2 is longer than 65536 bytes")) << l.output;
}

TEST_F(Hostile, RenderSizeIsCappedForTheFlagAndForScriptSizeLines) {
  const std::string script = file("size.jsonl");
  write_text(script, "{\"t\":0,\"event\":\"frame\"}\n{\"t\":0,\"event\":\"size\",\"width\":16384,\"height\":16384}\n");
  const ProcessRun s = quatview("render " + q(k_model) + " -o " + q(file("out.png")) + " --script " + q(script), 30);
  EXPECT_EQ(s.exit_code, 2) << s.output;
  EXPECT_TRUE(contains(s.output, "line 2: 16384x16384 is over the render-size cap")) << s.output;
  EXPECT_TRUE(contains(s.output, "67108864 pixels")) << s.output;
  if (!k_sanitized) {
    EXPECT_LT(s.max_rss_kib, 512 * 1024);
  }
  for (const char* size : {"65536x65536", "16384x8192", "0x10"}) {
    const ProcessRun r = quatview("render " + q(k_model) + " -o " + q(file("out.png")) + " --size " + size);
    EXPECT_EQ(r.exit_code, 2) << size << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "at most 16384 per side and 67108864 pixels")) << r.output;
  }
  // The largest square the cap allows still renders.
  EXPECT_EQ(quatview("render " + q(k_model) + " -o " + q(file("big.png")) + " --size 8192x8192", 120).exit_code, 0);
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
    const std::string buffer = k_triangle_buffer;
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
  const std::string accessor = k_triangle_accessor;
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
  if (!k_sanitized) {
    EXPECT_LT(r.max_rss_kib, 256 * 1024);
  }
}

// --- Exit codes ---

TEST_F(Hostile, StdoutThatCannotBeWrittenExitsThree) {
  for (const std::string& redirect : {std::string(">/dev/full"), std::string(">&-")}) {
    for (const std::string& command :
         {std::string("rotation convert quat:1,0,0,0"), "info " + q(k_model),
          "render " + q(k_model) + " --size 8x8 -o " + q(file("out.png")), std::string("rotation --help")}) {
      const ProcessRun r = quatview(command + " " + redirect);
      EXPECT_EQ(r.exit_code, 3) << command << " " << redirect << "\n" << r.output;
      EXPECT_TRUE(contains(r.output, "cannot write to standard output")) << r.output;
      EXPECT_EQ(line_count(r.output), 1) << r.output;
    }
  }
}

TEST_F(Hostile, OutputsThatCannotBeWrittenExitThreeAndBadInputTwo) {
  const ProcessRun png = quatview("render " + q(k_model) + " -o /nonexistent/dir/out.png");
  EXPECT_EQ(png.exit_code, 3) << png.output;
  const ProcessRun glb = quatview("generate aircraft -o /nonexistent/dir/plane.glb");
  EXPECT_EQ(glb.exit_code, 3) << glb.output;
  const ProcessRun model = quatview("render /nonexistent/model.glb -o " + q(file("out.png")));
  EXPECT_EQ(model.exit_code, 2) << model.output;
}

TEST_F(Hostile, RunningOutOfMemoryIsOneLineNotAnAbort) {
  if (k_sanitized) GTEST_SKIP() << "ASan needs terabytes of address space; ulimit -v stops it starting";
  const ProcessRun r = run_process(
      "ulimit -v 150000; exec " + shell_quote(k_bin) + " generate sphere --triangles 5000000 -o " + q(file("s.glb")),
      60);
  EXPECT_EQ(r.signal, 0) << r.output;
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "out of memory")) << r.output;
  EXPECT_EQ(line_count(r.output), 1) << r.output;
  EXPECT_FALSE(fs::exists(file("s.glb")));
}

TEST_F(Hostile, EveryHelpListsTheExitCodes) {
  for (const char* command : {"render --help", "generate --help", "info --help", "rotation --help"}) {
    const ProcessRun r = quatview(command);
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_TRUE(contains(r.output, "3 ")) << command << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "2 bad")) << command << "\n" << r.output;
  }
}

// --- Messages are safe to print ---

TEST_F(Hostile, ControlCharactersInInputAreEscaped) {
  const std::string esc = "$'\\033[31mred\\033[0m\\n\\a'";  // a shell ANSI-C string: ESC, newline, BEL
  for (const std::string& command :
       {"rotation convert quat:" + esc, "render " + esc + ".glb -o " + q(file("out.png")), "info " + esc,
        "render " + q(k_model) + " -o " + q(file("out.png")) + " --bogus" + esc, "frobnicate" + esc}) {
    const ProcessRun r = run_process("exec bash -c " + shell_quote(shell_quote(k_bin) + " " + command), 20);
    EXPECT_NE(r.exit_code, 0) << command;
    EXPECT_FALSE(contains(r.output, "\033")) << command << "\n" << r.output;
    EXPECT_FALSE(contains(r.output, "\a")) << command;
    EXPECT_TRUE(contains(r.output, "\\x1b[31mred")) << command << "\n" << r.output;
  }
}

TEST_F(Hostile, LongInputIsCutInMessages) {
  const std::string spec = "quat:" + std::string(120 * 1024, '7');
  const ProcessRun r = quatview("rotation convert " + q(spec));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LT(r.output.size(), 1024u) << r.output.size();
  EXPECT_TRUE(contains(r.output, "\xE2\x80\xA6")) << r.output;
  EXPECT_EQ(line_count(r.output), 1);
}

TEST_F(Hostile, DegenerateQuaternionsAreNamedByTheirNorm) {
  const ProcessRun tiny = quatview("rotation convert quat:1e-160,1e-160,1e-160,1e-160");
  EXPECT_EQ(tiny.exit_code, 2);
  EXPECT_TRUE(contains(tiny.output, "norm 2e-160 is too small to normalise")) << tiny.output;
  const ProcessRun huge = quatview("rotation convert quat:1e308,1e308,1e308,1e308");
  EXPECT_EQ(huge.exit_code, 2);
  EXPECT_TRUE(contains(huge.output, "is too large to normalise")) << huge.output;
  const ProcessRun zero = quatview("rotation convert quat:0,0,0,0");
  EXPECT_TRUE(contains(zero.output, "a zero quaternion is not a rotation")) << zero.output;
  // Small but normalisable: accepted, and the result is the unit quaternion.
  const ProcessRun small = quatview("rotation convert quat:0,3e-100,0,4e-100 --json");
  EXPECT_EQ(small.exit_code, 0) << small.output;
  EXPECT_TRUE(contains(small.output, "\"quat_wxyz\": [0, 0.59999999999999")) << small.output;
  EXPECT_TRUE(contains(small.output, ", 0, 0.8000000000000")) << small.output;
}

// The lecture's commands on hostile numbers: refused in one line naming the argument (exit 2), or answered,
// and never a NaN or infinity in any output.
TEST_F(Hostile, LectureCommandsNeverPrintNaN) {
  const std::pair<std::string, std::string> refused[] = {
      {"rotation interpolate rpy:-1e308,0,0 rpy:1e308,0,0 --method rpy", "FROM \"rpy:-1e308,0,0\""},
      {"rotation interpolate rpy:-1e308,0,0 rpy:1e308,0,0 --method rpy --json", "differ by more than a double"},
      {"rotation quat inverse quat:0,0,0,0", "argument 1 is the zero quaternion"},
      {"rotation quat inverse quat:0,0,0,1e-320", "argument 1 has norm"},
      {"rotation quat mul quat:1e308,1e308,0,0 quat:1e308,0,0,0", "overflows a double"},
      {"rotation quat mul quat:1e308,0,0,0 quat:1e308,0,0,0 quat:0,0,0,0", "overflows a double"},
      {"rotation quat norm quat:1e308,1e308,1e308,1e308", "overflows a double"},
      {"rotation quat scale 1e308 quat:1e308,0,0,0", "overflows a double"},
      {"rotation quat mul i quat:1,2", "argument 2 \"quat:1,2\""},
      {"rotation quat mul i quat:nan,0,0,0", "argument 2"},
      {"rotation quat sum i " + q("quat:1e400,0,0,0"), "argument 2"},
      {"rotation interpolate quat:1,0,0,0 quat:-1,0,0,0 --method slerp --long-way", "q and -q"},
  };
  for (const auto& [command, named] : refused) {
    const ProcessRun r = quatview(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_EQ(line_count(r.output), 1) << command << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, named)) << command << "\n" << r.output;
    EXPECT_FALSE(contains(r.output, "-nan") || contains(r.output, " nan") || contains(r.output, "inf,")) << r.output;
  }
  for (const std::string command :
       {"rotation interpolate rpy:-1e308,0,0 rpy:0,0,0 --method rpy --steps 3",
        "rotation quat inverse quat:0,0,0,1e-300", "rotation quat mul quat:1e-200,0,0,0 quat:1e-200,0,0,0",
        "rotation apply axis:0,0,1:90 1e300,-1e300,1e300 --explain",
        "rotation interpolate quat:1,0,0,0 quat:-0.9999999,0.0001,0,0 --method slerp --long-way --explain"}) {
    for (const std::string format : {"", " --json"}) {
      const ProcessRun r = quatview(command + format);
      EXPECT_EQ(r.exit_code, 0) << command << format << "\n" << r.output;
      EXPECT_FALSE(contains(r.output, "nan") || contains(r.output, "inf")) << command << format << "\n" << r.output;
    }
  }
}

}  // namespace
}  // namespace qv
