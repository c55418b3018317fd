// Keys in the real window act where the pointer is (viewer/typing_filter.h): letters over a panel never
// reach the view, a burst of typing over the view flips no mode, a single key after it does, and the
// recording replays to the same settings from its key lines alone.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "json/json_parse.h"
#include "window_run.h"

namespace qv {
namespace {

std::string setting(const JsonValue& state, const char* name) {
  const JsonValue* settings = state.find("settings");
  const JsonValue* value = settings ? settings->find(name) : nullptr;
  if (!value) return "(none)";
  if (value->is_string()) return value->string;
  if (value->is_bool()) return value->boolean ? "true" : "false";
  return std::to_string(value->number);
}

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(WindowKeys, LettersOverAPanelOrInABurstFlipNoModeAndTheRecordingReplaysThat) {
  // (135, 300): inside the left column's Trackball panel at 1280x800, on no text field.
  const WindowRun run = run_window("keys_stray_typing", "stray_typing", 135, 300);
  ASSERT_TRUE(run.state);
  EXPECT_EQ(run.exit_code, 0);
  // Only the last M acted: over the panel M A B did nothing, the burst M A B E P X nothing.
  EXPECT_EQ(setting(*run.state, "variant"), "incremental");
  EXPECT_EQ(setting(*run.state, "angle"), "single");
  EXPECT_EQ(setting(*run.state, "surface"), "bell");
  EXPECT_EQ(setting(*run.state, "spin"), "true");
  EXPECT_EQ(setting(*run.state, "frame"), "world");
  EXPECT_LT(degrees_between(run.orientation, glm::dquat(1, 0, 0, 0)), 1e-9);

  // The keys over the panel are not recorded; the burst and the last M are. Replayed without the `set`
  // lines the window wrote after its first (they would restore the settings whatever the keys did).
  std::ifstream recording(run.dir + "/record.jsonl");
  std::stringstream keys_only;
  int sets = 0;
  for (std::string line; std::getline(recording, line);) {
    if (line.find("\"event\":\"set\"") != std::string::npos && sets++ > 0) continue;
    keys_only << line << '\n';
  }
  EXPECT_EQ(count(keys_only.str(), "\"event\":\"key\""), 7) << keys_only.str();
  const std::string script = run.dir + "/keys_only.jsonl", replay_state = run.dir + "/replay_state.json";
  std::ofstream(script) << keys_only.str();
  const std::string command = std::string(QUATVIEW_BINARY) + " render " + QUATVIEW_BUNDLED_MODEL + " --script " +
                              script + " --state-out " + replay_state + " -o " + run.dir + "/replay.png";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const Expected<JsonValue> replay = parse_json(read_text(replay_state));
  ASSERT_TRUE(replay.has_value()) << replay_state;
  for (const char* name : {"variant", "angle", "surface", "spin", "frame", "snap_deg"})
    EXPECT_EQ(setting(*replay, name), setting(*run.state, name)) << name;
}

}  // namespace
}  // namespace qv
