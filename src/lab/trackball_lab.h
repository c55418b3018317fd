// trackball_lab.h: one pointer path replayed through every trackball variant (each surface x single /
// doubled angle x absolute / incremental, and the turntable) by the real Trackball, with the measures of
// Henriksen, Sporring and Hornbæk, "Virtual Trackballs Revisited" (IEEE TVCG 10(2):206-216, 2004). The
// camera is the identity, every replay starts at the same orientation (the identity unless given), spin
// and snapping are off; the measures are of the net rotation end * conj(start). Angles in degrees at this
// edge.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "lab/pointer_path.h"
#include "trackball/trackball_settings.h"

namespace qv {

struct LabVariant {
  std::string name;  // "sphere single absolute", ..., "arcball incremental", "turntable"
  TrackballSettings settings;
};

// The variants in table order, with the ball radius (fraction of half the shorter side) of every one. The
// arcball is listed once per mode: its angle rule is always doubled.
std::vector<LabVariant> lab_variants(float radius_fraction);

struct LabMeasures {
  LabVariant variant;
  glm::quat end{1.0f, 0.0f, 0.0f, 0.0f};  // orientation after the release
  std::optional<double> closed_loop_deg;  // closed paths: the net rotation (0 = path independent)
  double rim_jump_deg = 0.0;              // the largest rotation between consecutive events
  double homogeneity = 1.0;               // max / min angle per pixel over the disk
  double min_deg_per_px = 0.0, max_deg_per_px = 0.0;
  std::optional<double> roll_deg;  // closed paths: the net rotation's twist about the view axis, signed
  double follow_deg = 0.0;         // the grabbed ball point at the release vs the point under the cursor
};

struct LabResult {
  PointerPath path;
  float radius_fraction = 0.8f;
  glm::quat start{1.0f, 0.0f, 0.0f, 0.0f};
  std::vector<LabMeasures> variants;
};

// Replays `path` through every variant from the unit orientation `start`, the camera turned by
// camera_rotation (Trackball::set_camera_rotation). Precondition: path.points.size() >= 2, a positive window.
LabResult run_trackball_lab(const PointerPath& path, float radius_fraction,
                            const glm::quat& start = glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
                            const glm::quat& camera_rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f));

// The angle per pixel (degrees) of a one-pixel drag from px, the mean of the horizontal and the
// vertical one, for the settings in a window of the given size.
double angle_per_pixel_deg(const TrackballSettings& settings, glm::vec2 window, glm::vec2 px);

// The disk sampled on an n x n grid over the ball's bounding square (row 0 at the top): angle_per_pixel_deg
// inside the silhouette, NaN outside. The homogeneity uses the same samples within 0.95 of the radius.
std::vector<double> angle_per_pixel_grid(const TrackballSettings& settings, glm::vec2 window, int n);

}  // namespace qv
