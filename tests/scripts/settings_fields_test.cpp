// The settings table (trackball/settings_fields.h) drives every place a setting is named: for every row,
// a "set" line round-trips, a diff names exactly that row, apply sets it, an out-of-range value is one
// line's refusal, and the docs' list of settings is the table's.
#include "trackball/settings_fields.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scripts/event_script.h"
#include "scripts/settings_lines.h"

namespace qv {
namespace {

// A value of the row's that is not its default: the next choice, the other flag, a number inside the
// range that no float near the default equals.
double other_value(const SettingField& f, const SettingValues& defaults) {
  const double d = f.get(defaults);
  switch (f.kind) {
    case SettingKind::choice: return (static_cast<int>(d) + 1) % f.choice_count;
    case SettingKind::flag: return d != 0.0 ? 0.0 : 1.0;
    case SettingKind::number: {
      const double v = static_cast<float>(f.min + 0.3717 * (f.max - f.min));
      return v != d ? v : static_cast<float>(f.min + 0.6131 * (f.max - f.min));
    }
  }
  return d;
}

SettingsChange one_field(const SettingField& f, double value) {
  SettingsChange change;
  f.set(change.values, value);
  change.fields = setting_bit(f.name);
  return change;
}

ScriptEvent set_event(const SettingsChange& change) { return script_event(ChangeSettings{change}, 0.0); }

TEST(SettingsTable, NamesAreUniqueAndFitTheBits) {
  const std::vector<SettingField>& fields = setting_fields();
  ASSERT_LE(fields.size(), 8 * sizeof(SettingBits));
  for (std::size_t i = 0; i < fields.size(); ++i) {
    EXPECT_EQ(find_setting(fields[i].name), &fields[i]) << fields[i].name;
    EXPECT_EQ(setting_bit(fields[i].name), SettingBits(1) << i) << fields[i].name;
  }
  EXPECT_EQ(find_setting("no_such_setting"), nullptr);
}

TEST(SettingsTable, EveryFieldRoundTripsThroughASetLine) {
  for (const SettingField& f : setting_fields()) {
    const double value = other_value(f, SettingValues{});
    const std::string line = format_script_event(set_event(one_field(f, value)));
    const Expected<EventScript> parsed = parse_event_script(line);
    ASSERT_TRUE(parsed.has_value()) << f.name << ": " << parsed.error().message;
    ASSERT_EQ(parsed->events.size(), 1u);
    const SettingsChange& back = std::get<ChangeSettings>(parsed->events[0].command).change;
    EXPECT_EQ(changed_names(back), std::vector<std::string>{f.name}) << line;
    EXPECT_EQ(f.get(back.values), value) << line;
    EXPECT_EQ(format_script_event(parsed->events[0]), line);
  }
}

TEST(SettingsTable, ADiffOfOneChangedFieldNamesThatFieldAndApplySetsIt) {
  for (const SettingField& f : setting_fields()) {
    SettingValues before, after;
    f.set(after, other_value(f, before));
    const SettingsChange change = change_between(before, after);
    EXPECT_EQ(changed_names(change), std::vector<std::string>{f.name});
    SettingValues applied = before;
    apply(change, applied);
    EXPECT_EQ(f.get(applied), f.get(after)) << f.name;
    EXPECT_EQ(change_between(applied, after).fields, 0u) << f.name;
  }
}

TEST(SettingsTable, TheViewersInteractiveFramesIsDiffedAndAppliedLikeTheOthers) {
  SettingValues on, off;
  off.interactive_frames = false;
  const SettingsChange change = change_between(on, off);
  EXPECT_EQ(changed_names(change), std::vector<std::string>{"interactive_frames"});
  apply(change, on);
  EXPECT_FALSE(on.interactive_frames);
  // It is no trackball setting: STATE.json's "settings" leaves it out, a set line names it.
  EXPECT_EQ(format_settings_object(TrackballSettings{}).find("interactive_frames"), std::string::npos);
  EXPECT_EQ(trackball_setting_bits() & setting_bit("interactive_frames"), 0u);
}

TEST(SettingsTable, OutOfRangeValuesAreRefusedInOneLine) {
  for (const SettingField& f : setting_fields()) {
    if (f.kind != SettingKind::number) continue;
    for (const double bad : {f.max * 2.0 + 1.0, f.min - 1.0}) {
      std::ostringstream line;
      line << "{\"t\":0,\"event\":\"set\",\"" << f.name << "\":" << bad << "}";
      const Expected<EventScript> r = parse_event_script(line.str());
      ASSERT_FALSE(r.has_value()) << line.str();
      const std::string& message = r.error().message;
      EXPECT_EQ(message.rfind(std::string("line 1: ") + f.name + " must be in [", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  // Written out by hand, as the docs and a user read them.
  EXPECT_EQ(parse_event_script("{\"t\":0,\"event\":\"set\",\"gain\":0}").error().message,
            "line 1: gain must be in [0.01, 100]");
  EXPECT_EQ(parse_event_script("{\"t\":0,\"event\":\"set\",\"half_life_s\":-1}").error().message,
            "line 1: half_life_s must be in [0, 3600] seconds");
  EXPECT_EQ(parse_event_script("{\"t\":0,\"event\":\"set\",\"surface\":\"cube\"}").error().message,
            "line 1: bad surface \"cube\" (one of sphere, bell, arcball)");
  EXPECT_EQ(parse_event_script("{\"t\":0,\"event\":\"set\",\"spin\":1}").error().message,
            "line 1: \"spin\" must be true or false, not number");
  TrackballSettings s;
  s.snap_deg = 50.0f;
  EXPECT_EQ(validate(s).error().message, "snap_deg must be in [0, 45] degrees");
}

// --- The docs' list ---

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// The row as docs/event-script.md lists it: key, values with the default, meaning.
std::string docs_row(const SettingField& f) {
  const double d = f.get(SettingValues{});
  std::string values;
  switch (f.kind) {
    case SettingKind::choice:
      for (int i = 0; i < f.choice_count; ++i)
        values += std::string(i ? ", " : "") + "`\"" + f.choice_name(i) + "\"`" + (i == int(d) ? " (default)" : "");
      break;
    case SettingKind::flag: values = d != 0.0 ? "`true` (default), `false`" : "`false` (default), `true`"; break;
    case SettingKind::number:
      values = number_text(f.min) + "–" + number_text(f.max) + " (" + number_text(static_cast<float>(d)) + ")";
      break;
  }
  return std::string("| `") + f.name + "` | " + values + " | " + f.description + " |";
}

TEST(SettingsTable, TheDocsListIsTheTable) {
  std::ifstream in(QUATVIEW_SOURCE_DIR "/docs/event-script.md");
  ASSERT_TRUE(in) << "docs/event-script.md";
  std::vector<std::string> documented;
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("### Settings", 0) == 0) in_table = true;
    if (in_table && line.rfind("| `", 0) == 0) documented.push_back(line);
    if (in_table && line.rfind("### Example", 0) == 0) break;
  }
  std::string expected;
  for (const SettingField& f : setting_fields()) expected += docs_row(f) + "\n";
  std::string actual;
  for (const std::string& line : documented) actual += line + "\n";
  EXPECT_EQ(actual, expected) << "the rows docs/event-script.md's settings table should have:\n" << expected;
}

}  // namespace
}  // namespace qv
