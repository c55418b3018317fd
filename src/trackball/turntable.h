// turntable.h: the two-axis valuator with a fixed up axis (Blender's "turntable", libigl's
// two_axis_valuator_fixed_up): horizontal pointer motion turns the model about its own up axis, vertical
// motion about the camera's horizontal axis, so the image of the up axis stays in the camera's y-z plane
// (vertical on screen) and the model never rolls. Orientations are object-to-world unit quaternions; the
// camera is world_from_camera (camera space: x right, y up, z towards the viewer). Angles in radians.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace qv {

// Which of the model's axes is "up" (+Y is glTF's convention, +Z that of many CAD and GIS files).
enum class UpAxis { y, z };

inline glm::vec3 up_vector(UpAxis up) { return up == UpAxis::z ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0); }

// A pointer move of one ball radius turns a quarter turn (the sphere's centre-to-rim angle).
constexpr float kTurntableRadPerRadius = 1.57079632679489661923f;

// The elevation of the up axis as the camera sees it: atan2(u.z, u.y) for u the up axis in camera space;
// 0 upright, +pi/2 pointing at the viewer, +-pi upside down. A turn about the camera's x axis by a adds
// exactly a (mod 2 pi).
float turntable_elevation_rad(const glm::quat& q, const glm::quat& world_from_camera, UpAxis up);

// R(camera x, pitch) * base * R(up, yaw): yaw about the model's up axis, then pitch about the camera's
// horizontal axis (positive pitch tips the top towards the viewer).
glm::quat turntable_rotation(const glm::quat& base, const glm::quat& world_from_camera, UpAxis up, float yaw_rad,
                             float pitch_rad);

// The nearest orientation to q (the smallest turn) whose up axis is vertical on screen: the up axis is
// turned the shortest way into the camera's y-z plane. An up axis along the camera's x axis goes to +y.
glm::quat upright_orientation(const glm::quat& q, const glm::quat& world_from_camera, UpAxis up);

}  // namespace qv
