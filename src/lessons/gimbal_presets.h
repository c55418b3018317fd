// gimbal_presets.h: what the Euler gimbals panel's sliders mean. A preset is an Euler convention with a
// name for each angle; the plain one is the shared convention combo, its angles named by position.
//
// Frames: the lecture (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen) writes
// R(r, p, y) = Rz(y) Rx(p) Ry(r) for an aircraft with its nose along y, its wings along x and up along z
// (the lecture's frame). The model's own axes are glTF's, which the bundled aircraft follows
// (mesh/shapes.h): nose +z, up +y, wings along x. The aircraft preset is that product literally, the
// same rotation as `quatview rotation convert rpy:r,p,y`; while the panel is open the model is shown in
// the lecture's frame (lecture_from_model() turns its nose onto y and its up onto z), so roll turns
// about the nose as the slide draws it. Unticked, the same angles give the same rotation, and the panel
// says that roll then turns about the model's up.
//
// Apollo 11: the Apollo IMU's gimbals, per the Apollo Lunar Surface Journal page "Gimbal Angles, Gimbal
// Lock, and a Fourth Gimbal for Christmas" (E. M. Jones and P. Fjeld): the outer gimbal hangs on the
// navigation base (the spacecraft), the middle in the outer, the inner in the middle, and the stable
// member on the inner; for the Command Module the outer gimbal turns about the spacecraft's X (roll,
// along its length), the middle about Z (yaw), the inner about Y (pitch). The gimbal angles are Euler
// angles of the stable member measured from the navigation base, outer first: intrinsic "XZY" on the CM's
// axes with (roll, yaw, pitch). Drawn here, the world is the navigation base and the model the stable
// member, so the outermost ring is the outer gimbal. The CM's X, Y, Z go to the model's own nose, wings
// and up (z, x, y: a right-handed relabelling; the lecture's frame would need a mirror). Collins' pad
// values (104:59:43): roll 270, pitch 101, yaw 45.
//
// The lecture's table lists yaw, pitch, roll in that order; named_order maps that order onto the letters.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "math/euler.h"

namespace qv {

enum class GimbalPresetKind { convention, aircraft, apollo11 };

// Which axes the model is shown on while the panel is open.
enum class AxesFrame {
  model,    // glTF's: nose +z, up +y, wings x
  lecture,  // the lecture's: nose +y, up +z, wings x
};

struct GimbalPreset {
  GimbalPresetKind kind = GimbalPresetKind::convention;
  const char* title = "";                  // the preset combo's entry
  EulerConvention convention;              // on the frame's axes; angles in its letter order
  std::array<std::string, 3> angle_names;  // per letter: "roll", ... or "1st", "2nd", "3rd"
  std::array<const char*, 3> ring_names{{"outer", "middle", "inner"}};  // per letter (extrinsic: reversed)
  const char* formula = "";                                             // e.g. "R = Rz(yaw) Rx(pitch) Ry(roll)"
  std::optional<glm::dvec3> pad_deg;  // Apollo 11: Collins' pad values, in letter order
  AxesFrame frame = AxesFrame::model;
  // The letter of the lecture's table columns yaw, pitch, roll (named presets); 0, 1, 2 for the plain one.
  std::array<int, 3> named_order{{0, 1, 2}};
  std::array<const char*, 3> column_titles{{"1st", "2nd", "3rd"}};  // the table's columns, in named_order
};

inline constexpr int kGimbalPresetCount = 3;

// The preset of `kind`; `convention` is used by GimbalPresetKind::convention only. `lecture_frame` asks
// for the lecture's frame where the preset allows it (not Apollo's, which is on the model's axes).
GimbalPreset gimbal_preset(GimbalPresetKind kind, const EulerConvention& convention, bool lecture_frame = true);

// The rotation that shows the model in the lecture's frame: nose (+z) -> +y, up (+y) -> +z, wings x -> -x
// (180 degrees about (0, 1, 1)/sqrt 2).
glm::quat lecture_from_model();

// The triple in the table's order (yaw, pitch, roll) as the convention's letter order, and back.
glm::dvec3 letters_from_named(const GimbalPreset& preset, const glm::dvec3& named);
glm::dvec3 named_from_letters(const GimbalPreset& preset, const glm::dvec3& letters);

// What an axis (0 = x, 1 = y, 2 = z) is on the aircraft in `frame`: "wings", "up", "nose".
const char* frame_axis_name(int axis, AxesFrame frame);

// "roll: y (nose)" or "1st: Z (nose)": the angle, the axis it turns about (upper case: intrinsic, about
// the turned axes) and what that axis is on the aircraft as shown.
std::string slider_label(const GimbalPreset& preset, int letter);

}  // namespace qv
