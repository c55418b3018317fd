// command_lines.h: the event-script lines of the viewer's typed commands (viewer/viewer_command.h), read
// and written in one place: "orient" (SetOrientation: a `quatview rotation` SPEC, or the exact float
// quaternion the recorder writes), "camera" (SelectCamera), "open" (OpenFile), "action" (RunAction) and
// "set" (ChangeSettings: settings_lines.h). Format: docs/event-script.md.
#pragma once

#include <string_view>

#include "json/json_writer.h"
#include "scripts/line_parser.h"
#include "viewer/viewer_command.h"

namespace qv {

// Whether `event` names a command line.
bool is_command_event(std::string_view event);

// The fields of a command line of `event` (is_command_event); false with p's error on a problem.
bool parse_command_line(LineParser& p, std::string_view event, ViewerCommand* out);

// The command's fields after "t" and "event"; numbers in the shortest form that reads back exactly, so
// a recorded command replays to the same state.
void write_command_fields(JsonWriter& json, const ViewerCommand& command);

}  // namespace qv
