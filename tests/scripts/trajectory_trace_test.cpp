// The trajectory trace: its lines read back exactly, malformed lines are refused naming the line, and two
// traces are compared as rotations (q and -q the same) sample by sample, naming the first that differs.
// A replay samples once per script line and pauses at the multiples of its step (script_replay.h).
#include "scripts/trajectory_trace.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "math/quaternion.h"
#include "scripts/script_replay.h"
#include "temp_folder.h"

namespace qv {
namespace {

constexpr double kPi = 3.14159265358979323846;

TraceSample sample(int line, double t, const char* event, glm::quat q, bool spinning = false) {
  TraceSample s;
  s.line = line;
  s.t_s = t;
  s.event = event;
  s.orientation = q;
  s.mode = DragMode::incremental;
  s.spinning = spinning;
  return s;
}

glm::quat about_z_deg(double deg) { return glm::angleAxis(static_cast<float>(deg * kPi / 180.0), glm::vec3(0, 0, 1)); }

Expected<std::vector<TraceSample>> read_text(const TempFolder& folder, const std::string& text) {
  const std::string path = folder.file("trace.jsonl");
  std::ofstream(path, std::ios::binary) << text;
  return read_trace_file(path);
}

TEST(TrajectoryTrace, ALineReadsBackAsWritten) {
  TempFolder folder;
  const TraceSample s = sample(7, 0.25, "release", glm::normalize(glm::quat(0.9f, 0.1f, -0.3f, 0.2f)), true);
  EXPECT_EQ(format_trace_sample(s).rfind("{\"line\":7,\"t\":0.25,\"event\":\"release\",\"orientation\":[", 0), 0u);
  const Expected<std::vector<TraceSample>> back = read_text(folder, format_trace({s, s}) + "\n");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->size(), 2u);
  const TraceSample& r = back->front();
  EXPECT_EQ(r.line, 7);
  EXPECT_EQ(r.t_s, 0.25);
  EXPECT_EQ(r.event, "release");
  EXPECT_EQ(r.orientation, s.orientation);  // shortest round-trip text: exactly the same floats
  EXPECT_EQ(r.mode, DragMode::incremental);
  EXPECT_TRUE(r.spinning);
}

TEST(TrajectoryTrace, AMalformedLineIsRefusedNamingTheLine) {
  TempFolder folder;
  const std::string good = format_trace_sample(sample(1, 0, "size", glm::quat(1, 0, 0, 0))) + "\n";
  const struct {
    std::string line, says;
  } cases[] = {
      {"not json", "not JSON"},
      {"[1,2]", "not a JSON object"},
      {R"({"line":2,"t":0,"event":"move","orientation":[1,0,0,0],"mode":"absolute"})", "no \"spinning\""},
      {R"({"line":2,"t":0,"event":"move","orientation":[1,0,0,0],"mode":"absolute","spinning":false,"x":1})",
       "unknown key"},
      {R"({"line":2,"t":0,"event":"move","orientation":[2,0,0,0],"mode":"absolute","spinning":false})",
       "unit quaternion"},
      {R"({"line":2,"t":0,"event":"move","orientation":[1,0,0],"mode":"absolute","spinning":false})", "[w, x, y, z]"},
      {R"({"line":2,"t":-1,"event":"move","orientation":[1,0,0,0],"mode":"absolute","spinning":false})", "\"t\""},
      {R"({"line":2,"t":0,"event":"move","orientation":[1,0,0,0],"mode":"sideways","spinning":false})", "\"mode\""},
      {R"({"line":2.5,"t":0,"event":"move","orientation":[1,0,0,0],"mode":"absolute","spinning":false})", "\"line\""},
  };
  for (const auto& c : cases) {
    const Expected<std::vector<TraceSample>> read = read_text(folder, good + c.line + "\n" + good);
    ASSERT_FALSE(read) << c.line;
    EXPECT_EQ(read.error().kind, ErrorKind::bad_input);
    EXPECT_NE(read.error().message.find("line 2: "), std::string::npos) << read.error().message;
    EXPECT_NE(read.error().message.find(c.says), std::string::npos) << read.error().message;
    EXPECT_EQ(read.error().message.find('\n'), std::string::npos) << read.error().message;
  }
  EXPECT_FALSE(read_text(folder, "\n\n"));                      // no samples at all
  EXPECT_FALSE(read_trace_file(folder.file("missing.jsonl")));  // no file
  EXPECT_FALSE(read_trace_file("/dev/zero"));                   // not a regular file: refused, never read
}

TEST(TrajectoryTrace, MinusQIsTheSameOrientation) {
  const glm::quat q = glm::normalize(glm::quat(0.5f, 0.5f, -0.5f, 0.5f));
  const TraceComparison c = compare_traces({sample(1, 0, "move", q)}, {sample(1, 0, "move", -q)}, 0.0001);
  EXPECT_TRUE(c.pass) << c.summary;
  EXPECT_LT(c.max_angle_deg, 1e-3);
}

TEST(TrajectoryTrace, TheFirstSampleBeyondTheToleranceIsNamedWithItsAngle) {
  // Hand-worked: rotations about z by 0.5° and 3° against the identity differ by exactly those angles.
  const std::vector<TraceSample> reference{sample(1, 0, "size", about_z_deg(0)),
                                           sample(2, 0.5, "frame", about_z_deg(0)),
                                           sample(3, 1.0, "frame", about_z_deg(0))};
  const std::vector<TraceSample> actual{sample(1, 0, "size", about_z_deg(0)), sample(2, 0.5, "frame", about_z_deg(0.5)),
                                        sample(3, 1.0, "frame", about_z_deg(3))};
  const TraceComparison c = compare_traces(actual, reference, 0.1);
  EXPECT_FALSE(c.pass);
  EXPECT_EQ(c.first_difference, 1);
  EXPECT_NEAR(c.max_angle_deg, 3.0, 1e-3);
  EXPECT_NE(c.summary.find("line 2 (t 0.500 s, frame)"), std::string::npos) << c.summary;
  EXPECT_NE(c.summary.find("differs by 0.5"), std::string::npos) << c.summary;
  EXPECT_TRUE(compare_traces(actual, reference, 3.01).pass);
}

TEST(TrajectoryTrace, ModeSpinningLengthAndScriptAreCompared) {
  const glm::quat id(1, 0, 0, 0);
  const std::vector<TraceSample> reference{sample(1, 0, "press", id), sample(2, 0.1, "release", id, true)};
  std::vector<TraceSample> stopped = reference;
  stopped[1].spinning = false;
  EXPECT_NE(compare_traces(stopped, reference, 1).summary.find("not spinning, the reference spinning"),
            std::string::npos);
  std::vector<TraceSample> absolute = reference;
  absolute[0].mode = DragMode::absolute;
  EXPECT_EQ(compare_traces(absolute, reference, 1).first_difference, 0);
  std::vector<TraceSample> other_script = reference;
  other_script[1].event = "move";
  EXPECT_NE(compare_traces(other_script, reference, 1).summary.find("different scripts"), std::string::npos);
  const TraceComparison shorter = compare_traces({reference[0]}, reference, 1);
  EXPECT_EQ(shorter.first_difference, 1);
  EXPECT_NE(shorter.summary.find("has 1 samples, the reference 2"), std::string::npos) << shorter.summary;
}

TEST(ScriptReplayPauses, PausesAtEveryMultipleUpToTheEndIncludingRoundedOnes) {
  EXPECT_EQ(pause_count(1.0, 0.25), 5u);  // 0, 0.25, 0.5, 0.75, 1
  EXPECT_EQ(pause_count(0.3, 0.1), 4u);   // 3 * 0.1 = 0.30000000000000004 still counts as 0.3
  EXPECT_EQ(pause_count(0.0, 0.1), 1u);
  EXPECT_EQ(pause_count(0.99, 0.25), 4u);
  EXPECT_EQ(pause_count(1.0, 0.0), 0u);

  const Expected<EventScript> script = parse_event_script(
      "{\"t\":0,\"event\":\"size\",\"width\":400,\"height\":300}\n"
      "{\"t\":0.1,\"event\":\"orient\",\"spec\":\"axis:0,0,1:90\"}\n"
      "{\"t\":0.3,\"event\":\"orient\",\"spec\":\"axis:0,0,1:180\"}\n");
  ASSERT_TRUE(script) << script.error().message;
  Viewer viewer;
  viewer.set_window_size({400, 300});
  std::vector<double> times, angles_deg;
  int samples = 0;
  ReplayObserver observer;
  observer.after_event = [&](const ScriptEvent&, const Viewer&) { ++samples; };
  observer.pause_every_s = 0.1;
  observer.at_pause = [&](int k, double t, Viewer& v) {
    EXPECT_EQ(k, static_cast<int>(times.size()));
    times.push_back(t);
    angles_deg.push_back(angle_between(v.trackball().orientation(), glm::quat(1, 0, 0, 0)) * 180.0 / kPi);
    return true;
  };
  replay_event_script(*script, viewer, {0, 0}, observer);
  EXPECT_EQ(samples, 3);
  ASSERT_EQ(times.size(), pause_count(0.3, 0.1));
  // Each pause shows every line of t <= its time: the 90° turn from 0.1 s, the 180° one from 0.3 s.
  const double expected_deg[] = {0, 90, 90, 180};
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(angles_deg[k], expected_deg[k], 1e-3) << k;
}

}  // namespace
}  // namespace qv
