#include "lab/trackball_lab.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "math/quaternion.h"
#include "trackball/projection_surface.h"
#include "trackball/trackball.h"

namespace qv {
namespace {

constexpr double kDegPerRad = 57.295779513082320876798154814105;
constexpr int kHomogeneityGrid = 41;
constexpr double kHomogeneityDisk = 0.95;  // the rim itself is singular for the sphere (d asin / dd)

double degrees_between(const glm::quat& a, const glm::quat& b) {
  return angle_between(glm::dquat(a), glm::dquat(b)) * kDegPerRad;
}

Trackball lab_trackball(const TrackballSettings& settings, glm::vec2 window) {
  Trackball tb(settings);
  tb.set_viewport(window);
  return tb;
}

// The ball point under px as a direction: the variant's surface (the sphere's for the turntable).
glm::vec3 ball_direction(const Trackball& tb, glm::vec2 px) {
  const ProjectionSurface surface =
      tb.settings().mode == DragMode::turntable ? ProjectionSurface::sphere : tb.settings().surface;
  return glm::normalize(project_to_surface(surface, window_to_ball(px, tb.ball()), 1.0f));
}

double one_pixel_drag_deg(Trackball& tb, glm::vec2 px, glm::vec2 step) {
  tb.press(px, {}, 0.0);
  tb.move(px + step, 0.01);
  const double angle = degrees_between(glm::quat(1, 0, 0, 0), tb.orientation());
  tb.cancel();
  return angle;
}

// The angle about the view axis (z) of q's twist (swing-twist decomposition), signed, in (-180, 180].
double twist_about_view_deg(const glm::quat& q) {
  double a = 2.0 * std::atan2(double(q.z), double(q.w)) * kDegPerRad;
  if (a > 180.0) a -= 360.0;
  if (a <= -180.0) a += 360.0;
  return a;
}

LabMeasures measure(const LabVariant& variant, const PointerPath& path, const glm::quat& start,
                    const glm::quat& camera_rotation) {
  LabMeasures m;
  m.variant = variant;
  Trackball tb = lab_trackball(variant.settings, path.window);
  tb.set_camera_rotation(camera_rotation);
  tb.set_orientation(start);
  const glm::quat from = tb.orientation();  // renormalised
  glm::quat previous = from;
  tb.press(path.points.front(), {}, 0.0);
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    tb.move(path.points[i], 0.001 * double(i));
    m.rim_jump_deg = std::max(m.rim_jump_deg, degrees_between(previous, tb.orientation()));
    previous = tb.orientation();
  }
  tb.release(path.points.back(), 0.001 * double(path.points.size()));
  m.end = tb.orientation();
  const glm::quat net = glm::normalize(m.end * glm::conjugate(from));
  if (path.closed()) {
    m.closed_loop_deg = degrees_between(glm::quat(1, 0, 0, 0), net);
    m.roll_deg = twist_about_view_deg(net);
  }
  const glm::vec3 grabbed = ball_direction(tb, path.points.front());
  const glm::vec3 under_cursor = ball_direction(tb, path.points.back());
  const glm::vec3 moved = net * grabbed;
  m.follow_deg =
      std::atan2(double(glm::length(glm::cross(moved, under_cursor))), double(glm::dot(moved, under_cursor))) *
      kDegPerRad;

  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  const std::vector<double> grid = angle_per_pixel_grid(variant.settings, path.window, kHomogeneityGrid);
  for (int i = 0; i < kHomogeneityGrid; ++i) {
    for (int j = 0; j < kHomogeneityGrid; ++j) {
      const double x = -1.0 + (j + 0.5) * 2.0 / kHomogeneityGrid, y = 1.0 - (i + 0.5) * 2.0 / kHomogeneityGrid;
      const double v = grid[std::size_t(i * kHomogeneityGrid + j)];
      if (std::hypot(x, y) > kHomogeneityDisk || !(v > 0.0)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  m.min_deg_per_px = lo;
  m.max_deg_per_px = hi;
  m.homogeneity = hi / lo;
  return m;
}

}  // namespace

std::vector<LabVariant> lab_variants(float radius_fraction) {
  std::vector<LabVariant> out;
  auto add = [&](ProjectionSurface surface, ArcAngle angle, DragMode mode, std::string name) {
    TrackballSettings s;
    s.surface = surface;
    s.angle = angle;
    s.mode = mode;
    s.radius_fraction = radius_fraction;
    s.spin = false;
    s.snap_duration_s = 0.0f;
    out.push_back({std::move(name), s});
  };
  for (ProjectionSurface surface : {ProjectionSurface::sphere, ProjectionSurface::bell})
    for (ArcAngle angle : {ArcAngle::single, ArcAngle::doubled})
      for (DragMode mode : {DragMode::absolute, DragMode::incremental})
        add(surface, angle, mode, std::string(name_of(surface)) + " " + name_of(angle) + " " + name_of(mode));
  for (DragMode mode : {DragMode::absolute, DragMode::incremental})
    add(ProjectionSurface::arcball, ArcAngle::doubled, mode, std::string("arcball ") + name_of(mode));
  add(ProjectionSurface::sphere, ArcAngle::single, DragMode::turntable, "turntable");
  return out;
}

LabResult run_trackball_lab(const PointerPath& path, float radius_fraction, const glm::quat& start,
                            const glm::quat& camera_rotation) {
  LabResult result;
  result.path = path;
  result.radius_fraction = radius_fraction;
  result.start = start;
  for (const LabVariant& v : lab_variants(radius_fraction))
    result.variants.push_back(measure(v, path, start, camera_rotation));
  return result;
}

double angle_per_pixel_deg(const TrackballSettings& settings, glm::vec2 window, glm::vec2 px) {
  Trackball tb = lab_trackball(settings, window);
  return 0.5 * (one_pixel_drag_deg(tb, px, {1.0f, 0.0f}) + one_pixel_drag_deg(tb, px, {0.0f, 1.0f}));
}

std::vector<double> angle_per_pixel_grid(const TrackballSettings& settings, glm::vec2 window, int n) {
  std::vector<double> grid(std::size_t(n) * std::size_t(n), std::numeric_limits<double>::quiet_NaN());
  Trackball tb = lab_trackball(settings, window);
  const BallGeometry& ball = tb.ball();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const glm::vec2 p(float(-1.0 + (j + 0.5) * 2.0 / n), float(1.0 - (i + 0.5) * 2.0 / n));
      if (glm::length(p) >= 1.0f) continue;
      const glm::vec2 px = ball_to_window(p, ball);
      grid[std::size_t(i * n + j)] =
          0.5 * (one_pixel_drag_deg(tb, px, {1.0f, 0.0f}) + one_pixel_drag_deg(tb, px, {0.0f, 1.0f}));
    }
  }
  return grid;
}

}  // namespace qv
