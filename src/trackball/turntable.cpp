#include "trackball/turntable.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace qv {
namespace {

glm::vec3 up_in_camera(const glm::quat& q, const glm::quat& world_from_camera, UpAxis up) {
  return glm::conjugate(world_from_camera) * (q * up_vector(up));
}

}  // namespace

float turntable_elevation_rad(const glm::quat& q, const glm::quat& world_from_camera, UpAxis up) {
  const glm::vec3 u = up_in_camera(q, world_from_camera, up);
  return std::atan2(u.z, u.y);
}

glm::quat turntable_rotation(const glm::quat& base, const glm::quat& world_from_camera, UpAxis up, float yaw_rad,
                             float pitch_rad) {
  const glm::vec3 camera_x = world_from_camera * glm::vec3(1.0f, 0.0f, 0.0f);
  return glm::normalize(glm::angleAxis(pitch_rad, camera_x) * base * glm::angleAxis(yaw_rad, up_vector(up)));
}

glm::quat upright_orientation(const glm::quat& q, const glm::quat& world_from_camera, UpAxis up) {
  const glm::vec3 u = glm::normalize(up_in_camera(q, world_from_camera, up));
  const float in_plane = std::hypot(u.y, u.z);
  const glm::vec3 target = in_plane > 1e-6f ? glm::vec3(0.0f, u.y, u.z) / in_plane : glm::vec3(0.0f, 1.0f, 0.0f);
  // The shortest arc u -> target in camera space, applied in the world (last).
  const glm::vec3 axis = glm::cross(u, target);
  const float s = glm::length(axis);
  if (s < 1e-7f && glm::dot(u, target) > 0.0f) return glm::normalize(q);
  const float angle = std::atan2(s, glm::dot(u, target));
  const glm::vec3 axis_camera = s < 1e-7f ? glm::vec3(0.0f, 0.0f, 1.0f) : axis / s;
  const glm::quat turn = glm::angleAxis(angle, world_from_camera * axis_camera);
  return glm::normalize(turn * q);
}

}  // namespace qv
