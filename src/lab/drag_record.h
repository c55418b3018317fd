// drag_record.h: the last trackball drag as the pointer made it, kept for the lab ("compare this drag").
// Positions arrive in window units with the trackball's ball at that moment; the record hands the drag
// over as the lab replays named paths: the ball centred in its viewport, its radius as a radius_fraction,
// the orientation at the press and the camera's (the trackball's axes are the camera's).
#pragma once

#include <cstddef>
#include <optional>

#include <glm/gtc/quaternion.hpp>

#include "lab/pointer_path.h"
#include "trackball/ball_geometry.h"

namespace qv {

struct LabDrag {
  PointerPath path;  // ball centred in path.window
  float radius_fraction = 0.8f;
  glm::quat start{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat camera_rotation{1.0f, 0.0f, 0.0f, 0.0f};  // Trackball::camera_rotation() at the press
};

class DragRecord {
 public:
  static constexpr std::size_t kMaxPoints = 100000;  // a longer drag keeps its first points and its release

  void press(glm::vec2 px, glm::vec2 viewport, const BallGeometry& ball, const glm::quat& orientation,
             const glm::quat& camera_rotation);
  void move(glm::vec2 px);
  // Ends the drag; one that never moved (a click) keeps the previous record.
  void release(glm::vec2 px);
  const std::optional<LabDrag>& last() const { return last_; }

 private:
  bool active_ = false;
  LabDrag current_;
  glm::vec2 offset_{0.0f};  // added to window positions: the ball's centre to the viewport's
  std::optional<LabDrag> last_;
};

}  // namespace qv
