#include "viewer/scene_params.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "ui/axis_demo.h"

namespace qv {
namespace {

const glm::quat kIdentity(1.0f, 0.0f, 0.0f, 0.0f);

// Ghosts show absolute orientations, so they are drawn as in rotate-object mode whatever the camera does:
// turned about the pivot and shrunk about it. Each is seen as the model is, from straight in front (its
// own camera): drawn at the pivot, its picture then shifted to where pivot + offset projects, so equal
// orientations look equal in every cell (moved in the world instead, the rows above and below the centre
// were seen from below and above).
MeshDrawParams ghost_params(const MeshDrawParams& model, const GhostCopy& ghost, const SceneState& s,
                            const glm::quat& camera_axes) {
  MeshDrawParams g = model;
  g.orientation = glm::normalize(ghost.orientation * s.model_frame);
  g.axis_rotation = kIdentity;
  g.axis_as_matrix = false;
  const glm::mat4 camera_to_clip = s.camera.projection * s.camera.view;
  const glm::vec4 pivot_clip = camera_to_clip * glm::vec4(s.pivot, 1.0f);
  const glm::vec4 cell_clip = camera_to_clip * glm::vec4(s.pivot + ghost.offset, 1.0f);
  glm::mat4 shift(1.0f);  // in normalised device coordinates
  if (cell_clip.w > 0.0f && pivot_clip.w > 0.0f) {
    shift[3][0] = cell_clip.x / cell_clip.w - pivot_clip.x / pivot_clip.w;
    shift[3][1] = cell_clip.y / cell_clip.w - pivot_clip.y / pivot_clip.w;
  }
  g.projection = shift * s.camera.projection;
  g.view = s.camera.view * glm::translate(glm::mat4(1.0f), s.pivot) *
           glm::scale(glm::mat4(1.0f), glm::vec3(ghost.scale)) * glm::translate(glm::mat4(1.0f), -s.pivot);
  g.eye_world = s.camera.eye;
  g.light_dir_world = camera_axes * light_from_camera();
  g.rig_to_world = glm::mat3_cast(camera_axes);
  return g;
}

// A ring is the unit torus turned into its frame (u, v, u x v), scaled and moved to its centre, lit as the
// model is in rotate-object mode, in the teaching shading whatever the model's (the rings are diagram).
// False for a ring without a frame or a radius.
bool ring_params(const MeshDrawParams& model, const SceneRing& ring, const SceneState& s, MeshDrawParams& p) {
  const glm::vec3 u = glm::normalize(ring.u), v = glm::normalize(ring.v - glm::dot(ring.v, u) * u);
  if (!std::isfinite(u.x) || !std::isfinite(v.x) || !(ring.radius > 0.0f)) return false;
  p = model;
  p.orientation = glm::normalize(glm::quat_cast(glm::mat3(u, v, glm::cross(u, v))));
  p.pivot = glm::vec3(0.0f);
  p.axis_rotation = kIdentity;
  p.axis_as_matrix = false;
  p.view = s.camera.view * glm::translate(glm::mat4(1.0f), ring.center) *
           glm::scale(glm::mat4(1.0f), glm::vec3(ring.radius));
  p.eye_world = s.camera.eye;
  p.light_dir_world = glm::conjugate(s.tilt) * light_from_camera();
  p.pbr = false;
  return true;
}

}  // namespace

glm::vec3 light_from_camera() { return glm::normalize(glm::vec3(-0.45f, 0.65f, 0.6f)); }

PixelRect framebuffer_rect(const ScreenRect& r, glm::ivec2 window_size, glm::ivec2 framebuffer_size) {
  const glm::vec2 scale = glm::vec2(framebuffer_size) / glm::max(glm::vec2(window_size), glm::vec2(1.0f));
  int x0 = static_cast<int>(std::floor(r.x * scale.x)), x1 = static_cast<int>(std::ceil(r.right() * scale.x));
  int top = static_cast<int>(std::floor(r.y * scale.y)), bottom = static_cast<int>(std::ceil(r.bottom() * scale.y));
  x0 = std::clamp(x0, 0, framebuffer_size.x), x1 = std::clamp(x1, x0, framebuffer_size.x);
  top = std::clamp(top, 0, framebuffer_size.y), bottom = std::clamp(bottom, top, framebuffer_size.y);
  return {x0, framebuffer_size.y - bottom, x1 - x0, bottom - top};
}

void compute_scene_params(const SceneState& s, const ViewerSettings& settings, SceneDrawParams& out) {
  // --- Sizes and quality ---
  const float scale = std::clamp(s.quality.scale, InteractiveQuality::kMinScale, 1.0f);
  out.framebuffer_size = s.framebuffer_size;
  out.layer_size = scale < 1.0f ? glm::max(glm::ivec2(glm::ceil(glm::vec2(s.framebuffer_size) * scale)), glm::ivec2(1))
                                : s.framebuffer_size;
  out.window_size = s.window_size;
  out.view = s.viewport;
  out.view_px = framebuffer_rect(s.viewport, s.window_size, out.layer_size);
  out.view_on_screen = framebuffer_rect(s.viewport, s.window_size, s.framebuffer_size);
  out.lod_level = s.quality.lod_level;
  out.samples = s.quality.samples;
  out.scale = scale;
  out.mesh_generation = s.mesh_generation;
  out.background = settings.background;
  out.draws_model = !s.hide_model;

  // --- The model ---
  const AxisDemoSettings& demo = settings.axis_demo;
  const glm::quat q = s.orientation;
  // The camera's axes in world: the tilt undone, or the file camera's node rotation.
  const glm::quat camera_axes =
      s.file_camera_rotation ? glm::normalize(*s.file_camera_rotation) : glm::conjugate(s.tilt);
  const glm::vec3 light_world = camera_axes * light_from_camera();
  MeshDrawParams& p = out.model;
  p = MeshDrawParams{};
  p.pivot = s.pivot;
  p.projection = s.camera.projection;
  p.axis_rotation = s.axis_rotation;
  p.axis_pivot = demo.point;
  if (demo.enabled && demo.shader_form == AxisShaderForm::matrix) {  // the same turn, as the literal composite
    p.axis_as_matrix = true;
    p.axis_matrix = glm::mat4(axis_demo_composite(demo));
  }
  if (settings.orbit_camera) {
    // The camera orbits the pivot by q^-1: the same picture as turning the object by q, but the light
    // travels with the camera, so the model's shading stays put.
    const glm::mat4 orbit =
        glm::translate(glm::mat4(1.0f), s.pivot) * glm::mat4_cast(q) * glm::translate(glm::mat4(1.0f), -s.pivot);
    p.view = s.camera.view * orbit;
    p.orientation = s.model_frame;
    p.eye_world = s.pivot + glm::conjugate(q) * (s.camera.eye - s.pivot);
    p.light_dir_world = glm::conjugate(q) * light_world;
  } else {
    p.orientation = glm::normalize(q * s.model_frame);
    p.view = s.camera.view;
    p.eye_world = s.camera.eye;
    p.light_dir_world = light_world;
  }
  p.pbr = settings.shading == Shading::pbr;
  // The rig and the environment are fixed to the camera; in orbit mode its axes turn by q^-1 as well.
  p.rig_to_world = glm::mat3_cast(settings.orbit_camera ? glm::conjugate(q) * camera_axes : camera_axes);

  // --- Ghosts and rings ---
  out.ghosts.clear();
  if (s.ghosts)
    for (const GhostCopy& ghost : *s.ghosts) out.ghosts.push_back(ghost_params(p, ghost, s, camera_axes));
  out.rings.clear();
  if (s.rings)
    for (const SceneRing& ring : *s.rings) {
      RingDraw draw{ring.color, {}};
      if (ring_params(p, ring, s, draw.params)) out.rings.push_back(draw);
    }

  // --- Lines ---
  // The axis lives in the frame the model is drawn in (the orbit included); the panels' lines are in the
  // scene as seen with the object turned (gimbal rings follow the orientation, not the camera).
  out.axis_lines.clear();
  if (demo.enabled && demo.draw_axis && glm::length(demo.direction) > 1e-6f) {
    const glm::vec3 d = glm::normalize(demo.direction) * std::max(s.model_radius, 1e-3f) * 1.6f;
    out.axis_lines.segment(demo.point - d, demo.point + d, {1.0f, 0.85f, 0.2f, 1.0f});
  }
  out.world_to_clip = s.camera.projection * s.camera.view;
  if (s.world_lines)
    out.world_lines.vertices.assign(s.world_lines->vertices.begin(), s.world_lines->vertices.end());
  else
    out.world_lines.clear();
  const ScreenRect& v = s.viewport;
  out.overlay_to_clip = glm::ortho(v.x, v.x + std::max(v.w, 1.0f), v.y + std::max(v.h, 1.0f), v.y, -1.0f, 1.0f);
  if (s.overlay_lines)
    out.overlay_lines.vertices.assign(s.overlay_lines->vertices.begin(), s.overlay_lines->vertices.end());
  else
    out.overlay_lines.clear();
  // Lines keep their width on screen when the scene is drawn smaller and stretched (at least a pixel of
  // the layer: thinner ones break up).
  out.line_width_px = std::max(2.0f * scale, 1.0f);
  out.overlay_width_px = std::max(1.5f * scale, 1.0f);
}

}  // namespace qv
