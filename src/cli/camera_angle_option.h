// camera_angle_option.h: --camera-angle three-quarter|straight-on, one option of the window and of render
// (trackball/camera_angle.h): its help row, and its value or the settings table's default.
#pragma once

#include "cli/arg_parse.h"
#include "error/error.h"
#include "trackball/camera_angle.h"

namespace qv {

OptionSpec camera_angle_option_spec();
// The value given, else the default (SettingValues' camera_angle); a bad_input sentence for any other word.
Expected<CameraAngle> camera_angle_option(const ParsedArguments& given);

}  // namespace qv
