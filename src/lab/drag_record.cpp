#include "lab/drag_record.h"

#include <algorithm>
#include <vector>

namespace qv {

void DragRecord::press(glm::vec2 px, glm::vec2 viewport, const BallGeometry& ball, const glm::quat& orientation,
                       const glm::quat& camera_rotation) {
  active_ = true;
  current_ = LabDrag{};
  current_.path.name = "the last drag";
  current_.path.window = viewport;
  current_.start = orientation;
  current_.camera_rotation = camera_rotation;
  const float half_side = 0.5f * std::min(viewport.x, viewport.y);
  // Within the trackball's range of radius_fraction (trackball_settings.h).
  current_.radius_fraction = half_side > 0.0f ? std::clamp(ball.radius_px.x / half_side, 0.05f, 10.0f) : 0.8f;
  offset_ = viewport * 0.5f - ball.center_px;
  current_.path.points.push_back(px + offset_);
}

void DragRecord::move(glm::vec2 px) {
  if (active_ && current_.path.points.size() < kMaxPoints) current_.path.points.push_back(px + offset_);
}

void DragRecord::release(glm::vec2 px) {
  if (!active_) return;
  active_ = false;
  current_.path.points.push_back(px + offset_);
  const std::vector<glm::vec2>& p = current_.path.points;
  const bool moved = std::any_of(p.begin(), p.end(), [&](glm::vec2 q) { return q != p.front(); });
  if (moved) last_ = std::move(current_);
}

}  // namespace qv
