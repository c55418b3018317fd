#include "cli/camera_angle_option.h"

#include <string>

#include "text/printable.h"
#include "trackball/settings_fields.h"

namespace qv {

OptionSpec camera_angle_option_spec() {
  return {"--camera-angle", "", 1, "three-quarter|straight-on",
          std::string("look from 20 deg above and 30 deg to the right of the front, or\n"
                      "straight at it (default ") +
              name_of(SettingValues{}.camera_angle) + "); the camera turns, not the model"};
}

Expected<CameraAngle> camera_angle_option(const ParsedArguments& given) {
  const std::string* v = given.value("--camera-angle");
  if (!v) return SettingValues{}.camera_angle;
  if (const std::optional<CameraAngle> angle = parse_camera_angle(*v)) return *angle;
  return fail(ErrorKind::bad_input, "--camera-angle takes three-quarter or straight-on, got " + quoted_printable(*v));
}

}  // namespace qv
