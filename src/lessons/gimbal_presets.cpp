#include "lessons/gimbal_presets.h"

#include "math/named_euler.h"

namespace qv {

glm::quat lecture_from_model() {
  const float h = 0.70710678118654752f;
  return glm::quat(0.0f, 0.0f, h, h);
}

const char* frame_axis_name(int axis, AxesFrame frame) {
  static const char* kModel[3] = {"wings", "up", "nose"};
  static const char* kLecture[3] = {"wings", "nose", "up"};
  if (axis < 0 || axis > 2) return "?";
  return frame == AxesFrame::lecture ? kLecture[axis] : kModel[axis];
}

GimbalPreset gimbal_preset(GimbalPresetKind kind, const EulerConvention& convention, bool lecture_frame) {
  const AxesFrame asked = lecture_frame ? AxesFrame::lecture : AxesFrame::model;
  switch (kind) {
    case GimbalPresetKind::convention: {
      GimbalPreset p;
      p.title = "by convention";
      p.convention = convention;
      p.frame = asked;
      if (!convention.intrinsic) p.ring_names = {"inner", "middle", "outer"};
      p.angle_names = {"1st", "2nd", "3rd"};
      p.formula = convention.intrinsic ? "R = R1 R2 R3 (about the turned axes)" : "R = R3 R2 R1 (about the fixed axes)";
      return p;
    }
    case GimbalPresetKind::aircraft: {
      // The lecture's rpy exactly as the command line reads it: extrinsic y, x, z with (roll, pitch, yaw).
      const NamedEulerConvention* rpy = find_named_euler_convention("rpy");
      GimbalPreset p;
      p.kind = kind;
      p.title = "the lecture's rpy";
      p.formula = "R = Rz(yaw) Rx(pitch) Ry(roll): the lecture's R(r, p, y), as rotation convert rpy:r,p,y";
      p.convention = rpy->convention;
      p.ring_names = {"inner", "middle", "outer"};
      for (int i = 0; i < 3; ++i) p.angle_names[i] = rpy->angle_names[i];
      p.frame = asked;
      p.named_order = {2, 1, 0};
      p.column_titles = {"Yaw", "Pitch", "Roll"};
      return p;
    }
    case GimbalPresetKind::apollo11: {
      GimbalPreset p;
      p.kind = kind;
      p.title = "Apollo 11 IMU";
      // CM X (roll), Z (yaw), Y (pitch) on the model's nose (z), up (y), wings (x): intrinsic "ZYX".
      p.convention = *parse_euler_convention("ZYX");
      p.angle_names = {"roll", "yaw", "pitch"};
      // Each axis named once, by the model's letter the formula uses (the CM's X, Z, Y stay in the docs).
      p.formula =
          "R = Rz(roll) Ry(yaw) Rx(pitch): the outer gimbal rolls about z (the nose), the middle "
          "yaws about y (up), the inner pitches about x (the wings)";
      p.pad_deg = glm::dvec3(270.0, 45.0, 101.0);
      p.frame = AxesFrame::model;
      p.named_order = {1, 2, 0};
      p.column_titles = {"Yaw", "Pitch", "Roll"};
      return p;
    }
  }
  return gimbal_preset(GimbalPresetKind::convention, convention, lecture_frame);
}

glm::dvec3 letters_from_named(const GimbalPreset& preset, const glm::dvec3& named) {
  glm::dvec3 letters(0.0);
  for (int k = 0; k < 3; ++k) letters[preset.named_order[k]] = named[k];
  return letters;
}

glm::dvec3 named_from_letters(const GimbalPreset& preset, const glm::dvec3& letters) {
  glm::dvec3 named(0.0);
  for (int k = 0; k < 3; ++k) named[k] = letters[preset.named_order[k]];
  return named;
}

std::string slider_label(const GimbalPreset& preset, int letter) {
  int axis = preset.convention.axes[letter];
  char axis_letter = static_cast<char>((preset.convention.intrinsic ? 'X' : 'x') + axis);
  return preset.angle_names[letter] + ": " + axis_letter + " (" + frame_axis_name(axis, preset.frame) + ")";
}

}  // namespace qv
