// The public VirtualTrackball (include/quatview/trackball.h) on src/trackball's Trackball, behind a
// pointer so that the installed header names none of the internal types. The public Settings mirror
// TrackballSettings field by field; the static_asserts below keep their defaults and enumerators equal.
#include <quatview/trackball.h>

#include <utility>

#include "trackball/trackball.h"
#include "trackball/trackball_settings.h"

namespace qv {
namespace {

using Public = VirtualTrackball;

// --- One mapping between the public and the internal settings ---
static_assert(int(Public::Mode::incremental) == int(DragMode::incremental) &&
              int(Public::Mode::turntable) == int(DragMode::turntable));
static_assert(int(Public::UpAxis::z) == int(UpAxis::z));
static_assert(int(Public::ArcAngle::doubled) == int(ArcAngle::doubled));
static_assert(int(Public::Surface::sphere) == int(ProjectionSurface::sphere) &&
              int(Public::Surface::bell) == int(ProjectionSurface::bell) &&
              int(Public::Surface::arcball) == int(ProjectionSurface::arcball));
static_assert(int(Public::BallShape::ellipse) == int(BallShape::ellipse));
static_assert(int(Public::RotationFrame::object) == int(RotationFrame::object));

constexpr TrackballSettings to_internal(const Public::Settings& s) {
  TrackballSettings t;
  t.mode = static_cast<DragMode>(s.mode);
  t.angle = static_cast<ArcAngle>(s.angle);
  t.surface = static_cast<ProjectionSurface>(s.surface);
  t.ball = static_cast<BallShape>(s.ball);
  t.radius_fraction = s.radius_fraction;
  t.gain = s.gain;
  t.spin = s.spin;
  t.spin_half_life_s = s.spin_half_life_s;
  t.max_spin_deg_s = s.max_spin_deg_s;
  t.snap_deg = s.snap_deg;
  t.frame = static_cast<RotationFrame>(s.frame);
  t.snap_duration_s = s.snap_duration_s;
  t.up_axis = static_cast<UpAxis>(s.up_axis);
  t.clamp_elevation = s.clamp_elevation;
  t.flick_min_deg_s = s.flick_min_deg_s;
  return t;  // skip_back_transform, a teaching mistake on purpose, stays off
}

constexpr Public::Settings to_public(const TrackballSettings& t) {
  Public::Settings s;
  s.mode = static_cast<Public::Mode>(t.mode);
  s.angle = static_cast<Public::ArcAngle>(t.angle);
  s.surface = static_cast<Public::Surface>(t.surface);
  s.ball = static_cast<Public::BallShape>(t.ball);
  s.radius_fraction = t.radius_fraction;
  s.gain = t.gain;
  s.spin = t.spin;
  s.spin_half_life_s = t.spin_half_life_s;
  s.max_spin_deg_s = t.max_spin_deg_s;
  s.snap_deg = t.snap_deg;
  s.frame = static_cast<Public::RotationFrame>(t.frame);
  s.snap_duration_s = t.snap_duration_s;
  s.up_axis = static_cast<Public::UpAxis>(t.up_axis);
  s.clamp_elevation = t.clamp_elevation;
  s.flick_min_deg_s = t.flick_min_deg_s;
  return s;
}

// The defaults are the program's: a round trip of the internal defaults gives the public ones.
constexpr bool same(const Public::Settings& a, const Public::Settings& b) {
  return a.mode == b.mode && a.angle == b.angle && a.surface == b.surface && a.ball == b.ball &&
         a.radius_fraction == b.radius_fraction && a.gain == b.gain && a.spin == b.spin &&
         a.spin_half_life_s == b.spin_half_life_s && a.max_spin_deg_s == b.max_spin_deg_s && a.snap_deg == b.snap_deg &&
         a.frame == b.frame && a.snap_duration_s == b.snap_duration_s && a.up_axis == b.up_axis &&
         a.clamp_elevation == b.clamp_elevation && a.flick_min_deg_s == b.flick_min_deg_s;
}
static_assert(same(to_public(TrackballSettings{}), Public::Settings{}),
              "VirtualTrackball::Settings' defaults differ from TrackballSettings'");

}  // namespace

struct VirtualTrackball::Impl {
  Trackball trackball;
};

VirtualTrackball::VirtualTrackball() : impl_(std::make_unique<Impl>()) {}
VirtualTrackball::~VirtualTrackball() = default;
VirtualTrackball::VirtualTrackball(const VirtualTrackball& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
VirtualTrackball& VirtualTrackball::operator=(const VirtualTrackball& other) {
  if (this != &other) *impl_ = *other.impl_;
  return *this;
}
// Never an empty pointer, so a moved-from trackball needs no check in every call (the header says what it holds).
VirtualTrackball::VirtualTrackball(VirtualTrackball&& other) : impl_(std::make_unique<Impl>()) {
  std::swap(impl_, other.impl_);
}
VirtualTrackball& VirtualTrackball::operator=(VirtualTrackball&& other) noexcept {
  std::swap(impl_, other.impl_);
  return *this;
}

Status VirtualTrackball::set_settings(const Settings& settings) {
  const TrackballSettings internal = to_internal(settings);
  if (const Expected<void> valid = validate(internal); !valid) return Status::failure(valid.error().message);
  impl_->trackball.set_settings(internal);
  return Status::success();
}

VirtualTrackball::Settings VirtualTrackball::settings() const { return to_public(impl_->trackball.settings()); }

void VirtualTrackball::set_viewport(glm::vec2 window_size) { impl_->trackball.set_viewport(window_size); }
void VirtualTrackball::set_ball_center(glm::vec2 px) { impl_->trackball.set_ball_center(px); }
void VirtualTrackball::use_window_center() { impl_->trackball.use_window_center(); }

VirtualTrackball::Ball VirtualTrackball::ball() const {
  const BallGeometry& ball = impl_->trackball.ball();
  return {ball.center_px, ball.radius_px};
}

void VirtualTrackball::set_camera_rotation(const glm::quat& world_from_camera) {
  impl_->trackball.set_camera_rotation(world_from_camera);
}

bool VirtualTrackball::press(glm::vec2 px, double t_s) { return press(px, t_s, PressOptions{}); }
bool VirtualTrackball::press(glm::vec2 px, double t_s, PressOptions options) {
  return impl_->trackball.press(px, qv::PressOptions{options.constrain_to_axis}, t_s);
}
bool VirtualTrackball::move(glm::vec2 px, double t_s) { return impl_->trackball.move(px, t_s); }
bool VirtualTrackball::release(glm::vec2 px, double t_s) { return impl_->trackball.release(px, t_s); }
bool VirtualTrackball::cancel() { return impl_->trackball.cancel(); }
bool VirtualTrackball::update(double t_s) { return impl_->trackball.update(t_s); }

glm::quat VirtualTrackball::orientation() const { return impl_->trackball.orientation(); }
Rotation VirtualTrackball::rotation() const { return Rotation::from_quat(glm::dquat(orientation())); }
void VirtualTrackball::set_orientation(const glm::quat& q) { impl_->trackball.set_orientation(q); }
bool VirtualTrackball::turn_to(const glm::quat& q) { return impl_->trackball.turn_to(q); }
void VirtualTrackball::reset() { impl_->trackball.reset(); }
bool VirtualTrackball::undo() { return impl_->trackball.undo(); }
bool VirtualTrackball::redo() { return impl_->trackball.redo(); }
std::size_t VirtualTrackball::undo_depth() const { return impl_->trackball.undo_depth(); }
std::size_t VirtualTrackball::redo_depth() const { return impl_->trackball.redo_depth(); }
void VirtualTrackball::snap_to_nearest_canonical(double t_s) { impl_->trackball.snap_to_nearest_canonical(t_s); }
void VirtualTrackball::turn_upright(double t_s) { impl_->trackball.turn_upright(t_s); }

bool VirtualTrackball::dragging() const { return impl_->trackball.dragging(); }
bool VirtualTrackball::spinning() const { return impl_->trackball.spinning(); }
bool VirtualTrackball::snapping() const { return impl_->trackball.snapping(); }
VirtualTrackball::RotationFrame VirtualTrackball::spin_frame() const {
  return static_cast<RotationFrame>(impl_->trackball.spin_frame());
}
glm::vec3 VirtualTrackball::spin_axis() const { return impl_->trackball.spin_axis(); }
double VirtualTrackball::spin_speed_rad_s() const { return impl_->trackball.spin_speed_rad_s(); }

}  // namespace qv
