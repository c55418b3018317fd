// budget_cli_test.cpp: quatview run on inputs that cost more than they look and on text that tries to
// act on the terminal. Budgets are per model or per command, not per item: 40 textures of one 8192²
// image decode it once, a Draco header that lies is refused before libdraco sizes anything from it, a
// replay whose picks would draw too much is refused before it runs, a picture whose memory cannot be had
// is "out of memory" (never a crash, never "needs OSMesa"). Every run's time and peak memory are bounded.
// And every string from outside (the model's generator, extension and camera names, paths, GLFW's error
// text) reaches stdout and stderr escaped: no output holds a control byte but the newline.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "run_process.h"
#include "temp_folder.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

const std::string kBin = QUATVIEW_BINARY;
const std::string kModel = QUATVIEW_BUNDLED_MODEL;
const std::string kCorpus = std::string(HOSTILE_CORPUS_DIR) + "/models/";
// Under ASan the shadow memory inflates RSS and virtual size: memory bounds are checked in plain builds.
constexpr bool kSanitized = QUATVIEW_SANITIZED;

std::string q(const std::string& word) { return shell_quote(word); }
ProcessRun quatview(const std::string& arguments, const std::string& prefix = "") {
  return run_process(prefix + "exec " + q(kBin) + " " + arguments, 120.0);
}
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// --- Budgets ---

TEST(Budgets, FortyTexturesOfOneLargeImageDecodeItOnce) {
  // Before: a decode per texture, 40 x 256 MiB.
  const ProcessRun r = quatview("info " + q(kCorpus + "texture_shared_8192.glb") + " --no-levels");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "textures:     40 (1 decoded)")) << r.output;
  // One 8192² RGBA image is 256 MiB; decoding it holds stb's output and its copy.
  if (!kSanitized) {
    EXPECT_LT(r.max_rss_kib, 800 * 1024) << r.max_rss_kib << " KiB";
  }
}

TEST(Budgets, ADracoHeaderThatLiesIsRefusedBeforeLibdracoSizesAnything) {
  // An 85-byte stream declaring 10^8 triangles: libdraco alone spent 2.3 GB and 15 s on it before failing.
  const ProcessRun r = quatview("info " + q(kCorpus + "draco_header_faces.glb"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "the stream declares 100000000 triangles")) << r.output;
  EXPECT_LT(r.seconds, 5.0);
  if (!kSanitized) {
    EXPECT_LT(r.max_rss_kib, 200 * 1024) << r.max_rss_kib << " KiB";
  }
}

TEST(Budgets, AReplayPastItsWorkBudgetIsRefusedBeforeItRuns) {
  TempFolder folder;
  // A 3.7 KB script: the largest picture and 20 double-clicks, each a whole frame (39 s before).
  std::string script = "{\"t\":0,\"event\":\"size\",\"width\":8192,\"height\":8192}\n";
  for (int i = 0; i < 20; ++i) {
    for (const double t : {i * 1.0, i * 1.0 + 0.1}) {
      const std::string at = "\"t\":" + std::to_string(t) + ",";
      script += "{" + at + "\"event\":\"press\",\"x\":4096,\"y\":4096}\n{" + at +
                "\"event\":\"release\",\"x\":4096,\"y\":4096}\n";
    }
  }
  const std::string events = folder.file("clicks.jsonl"), png = folder.file("out.png");
  write_text(events, script);
  const ProcessRun r = quatview("render " + q(kModel) + " --script " + q(events) + " -o " + q(png));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "the script's 20 double-clicks and the pictures draw 21 frames of 8192x8192"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "refused before running")) << r.output;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_LT(r.seconds, 5.0);
}

TEST(Budgets, APictureWhoseMemoryCannotBeHadIsOutOfMemoryNeverACrash) {
  if (kSanitized) GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: ulimit -v cannot apply";
  TempFolder folder;
  const std::string png = folder.file("big.png");
  // 1 GB: before, SIGSEGV inside OSMesa (exit 139); 200 MB: before, "needs Mesa's OSMesa".
  for (const char* limit : {"1000000", "200000"}) {
    const ProcessRun r = quatview("render " + q(kModel) + " -o " + q(png) + " --size 8192x8192",
                                  std::string("ulimit -v ") + limit + "; ");
    EXPECT_EQ(r.exit_code, 2) << limit << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "out of memory")) << limit << "\n" << r.output;
    EXPECT_FALSE(contains(r.output, "needs Mesa's OSMesa")) << limit << "\n" << r.output;
    EXPECT_FALSE(fs::exists(png)) << limit;
  }
}

// --- Text from outside ---

// Bytes that act on a terminal: C0 controls but the newline, DEL, and C1 controls in UTF-8 (C2 80-9F).
std::string control_bytes_in(const std::string& text) {
  std::string found;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const bool c1 = c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                    static_cast<unsigned char>(text[i + 1]) < 0xA0;
    if ((c < 0x20 && c != '\n') || c == 0x7F || c1) found += "byte " + std::to_string(i) + " ";
  }
  return found;
}

TEST(OutsideText, NoOutputHoldsAControlByteButTheNewline) {
  TempFolder folder;
  // ESC sequences (clear the screen, set the title), CR LF (a fake line), DEL and C1's CSI, in every
  // string `info` prints from a model; and in the file names.
  const std::string evil = "\\u001b[2J\\r\\nfake: line\\u007f\\u009b31m\\u0007";
  const std::string gltf =
      R"({"asset":{"version":"2.0","generator":")" + evil + R"("},"extensionsUsed":["EXT_)" + evil +
      R"("],"scene":0,"scenes":[{"nodes":[0,1]}],"nodes":[{"mesh":0},{"camera":0}],)"
      R"("cameras":[{"name":")" +
      evil +
      R"(","type":"perspective","perspective":{"yfov":0.5,"znear":0.1}}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"buffers":[{"byteLength":36,"uri":)"
      R"("data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})";
  const std::string model = folder.file("model\x1b[2J\r\n.gltf");
  write_text(model, gltf);
  const std::string png = folder.file("out\x1b]0;x\x07\r.png"), glb = folder.file("gen\x1b[1m\n.glb");
  const struct {
    std::string what, command;
  } runs[] = {
      {"info", "info " + q(model) + " --no-levels"},
      {"info --json", "info " + q(model) + " --json --no-levels"},
      {"info of a missing file", "info " + q(model + "\x1b[31m")},
      {"render", "render " + q(model) + " -o " + q(png) + " --size 16x16"},
      {"generate", "generate aircraft -o " + q(glb)},
      // GLFW's error names the display it could not open.
      {"the window", "env DISPLAY=" + q("\x1b[2J\r\n:77") + " " + q(kBin) + " " + q(model)},
  };
  for (const auto& run : runs) {
    const ProcessRun r = run.what == "the window" ? run_process("exec " + run.command, 60.0) : quatview(run.command);
    EXPECT_NE(r.exit_code, -1) << run.what << "\n" << r.output;
    EXPECT_EQ(control_bytes_in(r.output), "") << run.what << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "\\x1b[") || contains(r.output, "\\u001b["))
        << run.what << ": the escape is shown, not dropped\n"
        << r.output;
  }
}

}  // namespace
}  // namespace qv
