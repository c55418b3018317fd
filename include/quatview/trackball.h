// quatview/trackball.h: the virtual trackball, the library quatview::trackball (quatview::rotation and
// GLM only: no GL, no window; link quatview::trackball or `pkg-config quatview-trackball`). Pointer
// events in, a unit quaternion out: the object-to-world orientation of what you draw, renormalised on
// every change, never NaN.
//
// Conventions:
//   - Pointer positions in window units: origin at the window's top-left corner, y down (what GLFW's
//     cursor callback gives; on a HiDPI screen these are not framebuffer pixels).
//   - Times in seconds on any monotonic clock (glfwGetTime()). Spin is a closed form of the time since
//     release, so the same instant gives the same orientation at 30, 60 or 144 frames per second.
//   - The drag turns about an axis born in camera space (x right, y up, z towards the viewer); the
//     camera's own orientation in the world is set_camera_rotation() (identity by default).
//   - Angles in settings are degrees and durations seconds (the names say so).
//   - Every event and update() returns whether the orientation changed (redraw when it did).
#pragma once

#include <cstddef>
#include <memory>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <quatview/export.h>
#include <quatview/result.h>
#include <quatview/rotation.h>

namespace qv {

class QUATVIEW_API VirtualTrackball {
 public:
  // absolute: rotation(press point -> current point) * press orientation, path independent.
  // incremental: rotation(previous point -> current point) accumulated event by event.
  // turntable: horizontal motion turns about the model's up axis, vertical about the screen's horizontal
  // axis (libigl's two-axis valuator with a fixed up); the model never rolls (surface and angle unused).
  enum class Mode { absolute, incremental, turntable };
  // single: the arc angle between the two points on the ball; doubled: Shoemake's q = p1 p0*, twice
  // the arc angle, exactly transitive (a closed loop returns to the start).
  enum class ArcAngle { single, doubled };
  // sphere: outside the ball the point is pulled to the rim; bell: Bell's hyperbolic sheet beyond
  // r/sqrt(2), no dead zone; arcball: Shoemake's arcball (the sphere, always with the doubled angle).
  enum class Surface { sphere, bell, arcball };
  // circle: one radius (equal drags give equal angles in every direction); ellipse: x and y scaled by the
  // window's width and height separately.
  enum class BallShape { circle, ellipse };
  // world: the drag rotation is applied last (q = R q, axes fixed to the scene); object: first
  // (q = q R, axes of the model). Snapping, the Shift constraint and spin use this frame's axes.
  enum class RotationFrame { world, object };
  // The model's axis that the turntable keeps vertical on screen (and turn_upright() makes vertical).
  enum class UpAxis { y, z };

  struct Settings {
    Mode mode = Mode::absolute;
    ArcAngle angle = ArcAngle::single;
    Surface surface = Surface::bell;
    BallShape ball = BallShape::circle;
    float radius_fraction = 0.8f;   // ball radius / half the shorter window side (ellipse: each half side); 0.05-10
    float gain = 1.0f;              // multiplies the drag angle; 0.01-100
    bool spin = true;               // keep turning after a flick (moved within 0.1 s before release)
    float spin_half_life_s = 0.5f;  // the spin's speed halves every this many seconds; 0 = constant spin; 0-3600
    float max_spin_deg_s = 720.0f;  // spin speed clamp; 0-100000
    float snap_deg = 0.0f;          // lock the drag axis to a coordinate axis within this angle; 0 = off; 0-45
    RotationFrame frame = RotationFrame::world;
    float snap_duration_s = 0.25f;  // the slerp of snap_to_nearest_canonical(); 0 = instant; 0-60
    UpAxis up_axis = UpAxis::y;     // the turntable's up axis
    bool clamp_elevation = true;    // turntable: the up axis never tips over towards or away from the viewer
    float flick_min_deg_s =
        90.0f;  // a release turning slower than this does not spin; 0 = any that moved in the last 50 ms
  };

  // The ball on the window, in window units.
  struct Ball {
    glm::vec2 center_px{0.0f};
    glm::vec2 radius_px{1.0f};  // x and y radii; equal for a circle
  };

  struct PressOptions {
    bool constrain_to_axis = false;  // the whole drag turns about the frame's axis nearest the press (Shift)
  };

  VirtualTrackball();  // default Settings, identity orientation, no viewport yet
  ~VirtualTrackball();
  VirtualTrackball(const VirtualTrackball& other);
  VirtualTrackball& operator=(const VirtualTrackball& other);
  // A moved-from trackball stays usable: a default one (construction) or the other's former state (assignment).
  VirtualTrackball(VirtualTrackball&& other);
  VirtualTrackball& operator=(VirtualTrackball&& other) noexcept;

  // --- Configuration ---
  // Refuses a value out of range (the sentence names the field and its range) and keeps the old settings.
  Status set_settings(const Settings& settings);
  Settings settings() const;
  // The window's size in window units. Until it is positive and finite, presses are ignored.
  void set_viewport(glm::vec2 window_size);
  // Centre the ball on px (e.g. the projected model centre) instead of the window's centre.
  void set_ball_center(glm::vec2 px);
  void use_window_center();
  Ball ball() const;
  // The camera's orientation in the world (turns camera-space axes into world axes); normalised.
  void set_camera_rotation(const glm::quat& world_from_camera);

  // --- Pointer events (left button) ---
  // A press stops any spin or snap where it is.
  bool press(glm::vec2 px, double t_s);
  bool press(glm::vec2 px, double t_s, PressOptions options);
  bool move(glm::vec2 px, double t_s);  // ignored unless dragging
  // Ends the drag (one undo step); after a flick, with spin on, starts spinning at the release speed.
  bool release(glm::vec2 px, double t_s);
  // Esc: during a drag, back to the press orientation exactly; otherwise stops spin and snapping.
  bool cancel();
  // Advances spin and the snap animation to t_s. Call every frame with the frame's time.
  bool update(double t_s);

  // --- Orientation ---
  glm::quat orientation() const;             // unit, object to world
  Rotation rotation() const;                 // the same in double
  void set_orientation(const glm::quat& q);  // normalised; stops drag, spin and snap; no undo step
  bool turn_to(const glm::quat& q);          // the same as one undo step; false when already there
  void reset();                              // to the identity, as one undo step
  bool undo();                               // whole drags, resets, turns and snaps (256 steps kept)
  bool redo();
  std::size_t undo_depth() const;
  std::size_t redo_depth() const;
  // Slerps to the nearest of the 24 axis-aligned orientations over snap_duration_s (one undo step).
  void snap_to_nearest_canonical(double t_s);
  // Slerps the same way to the nearest orientation whose up axis (Settings::up_axis) is vertical on
  // screen, with no roll (one undo step).
  void turn_upright(double t_s);

  // --- State ---
  bool dragging() const;
  bool spinning() const;
  bool snapping() const;
  RotationFrame spin_frame() const;  // the frame at release
  glm::vec3 spin_axis() const;       // unit, in spin_frame() coordinates
  double spin_speed_rad_s() const;   // at the last update() (0 when not spinning)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace qv
