// settings_fields.h: the one table of the settings an event script's "set" line may name — every field
// of TrackballSettings and the viewer's interactive_frames and camera_angle — one row each {name, member, kind, range
// or choices, description}. Parsing and writing "set" lines, STATE.json's "settings", validate(), diffing
// (change_between), applying and the docs' list (docs/event-script.md, compared by a test) all read the
// rows, so a new setting is one new row in settings_fields.cpp. Numbers are floats in the units their
// names say (degrees, seconds); a choice is an enum whose values 0 .. count-1 are named by name_of().
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "error/error.h"
#include "trackball/camera_angle.h"
#include "trackball/trackball_settings.h"

namespace qv {

// Everything a "set" line may change: the trackball's settings, and the viewer's, which a replay carries
// beside them.
struct SettingValues {
  TrackballSettings trackball;
  // The viewer's: lighter frames while moving (viewer/frame_quality.h). Only the window draws interactive
  // frames; a headless replay keeps the value and draws its still picture.
  bool interactive_frames = true;
  // The viewer's: where its camera looks from (camera_angle.h); the trackball's camera-space axes turn with it.
  CameraAngle camera_angle = CameraAngle::three_quarter;
};

enum class SettingKind { choice, flag, number };

struct SettingField {
  const char* name;  // as a "set" line and STATE.json write it
  SettingKind kind;
  bool kOfTrackball;  // false: the viewer's (a "set" line names it; STATE.json's "settings" does not)
  int choice_count;   // choice: the enum's values are 0 .. choice_count - 1
  const char* (*choice_name)(int value);       // choice: the word for a value (name_of)
  float min, max;                              // number: the accepted range, inclusive
  const char* unit;                            // number: "" or " seconds" / " degrees", after the range in a refusal
  const char* description;                     // one line: the docs' "meaning" column
  double (*get)(const SettingValues& values);  // choice: the enum's value; flag: 0 or 1
  void (*set)(SettingValues& values, double value);  // the same encoding; a number is stored as a float
};

// Every row, in the order lines and documents list them.
const std::vector<SettingField>& setting_fields();
// The row named `name`, or nullptr.
const SettingField* find_setting(std::string_view name);

// A number in its row's range (finite, within [min, max]); otherwise a bad_input error in one line:
// "gain must be in [0.01, 100]". Choices and flags are always in range once parsed.
Expected<void> check_setting(const SettingField& field, double value);

// --- Changes: which fields a "set" line names ---
// Bit i stands for setting_fields()[i].
using SettingBits = std::uint32_t;
SettingBits setting_bit(std::string_view name);  // 0 for an unknown name
SettingBits trackball_setting_bits();            // every row of the trackball's

// A "set" line changes only the fields it names; the others keep their earlier values.
struct SettingsChange {
  SettingValues values;  // meaningful only for the fields in `fields`
  SettingBits fields = 0;
  bool names(std::string_view name) const { return (fields & setting_bit(name)) != 0; }
};
// Every field of `values`; with_viewer false: the trackball's only.
SettingsChange change_all(const SettingValues& values, bool with_viewer = true);
void apply(const SettingsChange& change, SettingValues& values);
// The fields in which `after` differs from `before`, with after's values.
SettingsChange change_between(const SettingValues& before, const SettingValues& after);
// The names of the fields a change names, in table order.
std::vector<std::string> changed_names(const SettingsChange& change);

}  // namespace qv
