// settings_lines.h: the settings as JSON, read and written from the settings table (trackball/
// settings_fields.h) alone: a "set" line's fields and STATE.json's "settings" object. Choices are their
// names, flags true / false, numbers in the shortest form that reads back to the same float.
#pragma once

#include <string>

#include "json/json_writer.h"
#include "scripts/line_parser.h"
#include "trackball/settings_fields.h"

namespace qv {

// The fields of a "set" line (every key but "t" and "event" must be a setting, at least one): a value of
// the wrong type, an unknown choice or a number out of its range is refused in one line.
bool parse_settings_line(LineParser& p, SettingsChange* change);

// Each field the change names, in table order.
void write_settings_fields(JsonWriter& json, const SettingsChange& change);

// The trackball's settings as one JSON object with a "set" line's keys and numbers ({"variant":
// "absolute",...}): STATE.json's "settings".
std::string format_settings_object(const TrackballSettings& settings);

}  // namespace qv
