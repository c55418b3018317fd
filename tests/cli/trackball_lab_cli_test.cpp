// `quatview trackball-lab` run as a separate process: every named path prints a row per variant, --json
// parses with the documented keys, bad input is one line and exit 2, --out writes only its own files, in
// the folder given, and refuses what is not a folder (exit 3).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "image/png_io.h"
#include "json/json_parse.h"
#include "run_process.h"

namespace qv {
namespace {

namespace fs = std::filesystem;

ProcessRun lab(const std::string& args) { return run_process(std::string(QUATVIEW_BINARY) + " trackball-lab " + args); }

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("quatview_lab_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(TrackballLabCli, EveryNamedPathPrintsARowPerVariant) {
  for (const char* path : {"line", "circle", "loop-back", "rim-crossing", "spiral"}) {
    const ProcessRun r = lab(path);
    ASSERT_EQ(r.exit_code, 0) << path << ": " << r.output;
    EXPECT_EQ(lines(r.output), 2 + 11) << r.output;  // the path line, the header, 11 variants
    EXPECT_NE(r.output.find("turntable"), std::string::npos);
    EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
  }
}

TEST(TrackballLabCli, JsonHasTheDocumentedKeysAndTheClosedForm) {
  const ProcessRun r = lab("circle --size 0.2 --radius 0.8 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Expected<JsonValue> json = parse_json(r.output);
  ASSERT_TRUE(json.has_value()) << json.error().message;
  const JsonValue* variants = json->find("variants");
  ASSERT_TRUE(variants && variants->is_array());
  ASSERT_EQ(variants->array.size(), 11u);
  const double cap = 2.0 * 3.14159265358979323846 * (1.0 - std::sqrt(1.0 - 0.0625)) * 180.0 / 3.14159265358979323846;
  for (const JsonValue& v : variants->array) {
    for (const char* key : {"name", "surface", "angle", "mode", "closed_loop_deg", "rim_jump_deg", "homogeneity",
                            "roll_deg", "follow_deg", "end_quat_wxyz"})
      EXPECT_NE(v.find(key), nullptr) << key;
    if (v.find("name")->string == "sphere single incremental") {
      EXPECT_NEAR(v.find("closed_loop_deg")->number, cap, 0.05);
    }
  }
  const ProcessRun open = lab("line --json");
  const Expected<JsonValue> open_json = parse_json(open.output);
  ASSERT_TRUE(open_json.has_value());
  EXPECT_TRUE(open_json->find("variants")->array[0].find("closed_loop_deg")->is_null());
}

TEST(TrackballLabCli, BadInputIsOneLineAndExitTwo) {
  const fs::path dir = fresh_dir("bad");
  const fs::path not_script = dir / "notes.txt";
  std::ofstream(not_script) << "this is not an event script\n";
  const fs::path no_drag = dir / "no_drag.jsonl";
  std::ofstream(no_drag) << "{\"t\":0,\"event\":\"frame\"}\n";
  for (const std::string& args :
       {std::string("square"), std::string("circle --size 0"), std::string("circle --size -1"),
        std::string("circle --radius 0"), std::string("circle --radius -0.5"), std::string("circle --size nan"),
        std::string("--script ") + not_script.string(), std::string("--script ") + no_drag.string(),
        std::string("--script ") + (dir / "missing.jsonl").string(), std::string(""), std::string("line circle")}) {
    const ProcessRun r = lab(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_EQ(lines(r.output), 1) << args << ": " << r.output;
  }
}

TEST(TrackballLabCli, ARecordedDragIsReplayed) {
  const fs::path dir = fresh_dir("script");
  const fs::path script = dir / "drag.jsonl";
  std::ofstream(script) << "{\"t\":0,\"event\":\"size\",\"width\":800,\"height\":800}\n"
                           "{\"t\":0,\"event\":\"press\",\"x\":400,\"y\":400}\n"
                           "{\"t\":0.1,\"event\":\"move\",\"x\":720,\"y\":400}\n"
                           "{\"t\":0.2,\"event\":\"release\",\"x\":720,\"y\":400}\n";
  const ProcessRun r = lab("--script " + script.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Expected<JsonValue> json = parse_json(r.output);
  ASSERT_TRUE(json.has_value());
  // Centre to rim (320 px of a 0.8 ball in 800 px): a quarter turn on the sphere.
  const JsonValue& first = json->find("variants")->array[0];
  EXPECT_NEAR(2.0 * std::acos(std::fabs(first.find("end_quat_wxyz")->array[0].number)) * 180.0 / 3.14159265358979323846,
              90.0, 1e-3);
}

TEST(TrackballLabCli, OutWritesEachVariantsPictureAndTheOverviewOnlyThere) {
  const fs::path dir = fresh_dir("out");
  const ProcessRun r = lab("circle --size 0.2 --out " + dir.string() + " --picture-size 64");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().extension(), ".png") << e.path();  // no temporaries left behind
  }
  EXPECT_EQ(files, 12);
  const Expected<Image> pair = read_png((dir / "turntable.png").string());
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->height, 64);
  EXPECT_EQ(pair->width, 2 * 64 + 4);
  // The heat map's centre is coloured, its corner is the grey outside the disk.
  EXPECT_NE(pair->pixel(32, 32), pair->pixel(0, 0));

  const fs::path file = dir / "sphere-single-absolute.png";
  const ProcessRun not_dir = lab("circle --out " + file.string());
  EXPECT_EQ(not_dir.exit_code, 3) << not_dir.output;
  EXPECT_EQ(lines(not_dir.output), 1);
}

}  // namespace
}  // namespace qv
