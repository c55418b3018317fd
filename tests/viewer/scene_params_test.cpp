// The scene's draw parameters as a pure function of the viewer's state (viewer/scene_params.h), without GL:
// the model's shader parameters for a given orientation in both rotation modes, the ghost copies the
// comparison lays side by side, the shading, the viewport in pixels at a reduced scale and on a HiDPI
// framebuffer. And the cache key (viewer/scene_key.h): changing any one member of the parameters, or any
// one shader parameter of the model, changes it; every member has its mutator here, counted against the
// struct's members, so a parameter added without one fails.
#include "viewer/scene_params.h"

#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "render/pixel_rects.h"
#include "viewer/aggregate_fields.h"
#include "viewer/scene_key.h"

namespace qv {
namespace {

constexpr float kPi = 3.14159265358979f;

glm::quat turn_deg(float deg, glm::vec3 axis) { return glm::angleAxis(deg * kPi / 180.0f, axis); }

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// The vertex shader's model transform (shaders/mesh.vert): v turned by q about the pivot.
glm::vec3 turned(const MeshDrawParams& p, glm::vec3 v) { return p.pivot + p.orientation * (v - p.pivot); }

glm::vec3 through(const glm::mat4& m, glm::vec3 v) { return glm::vec3(m * glm::vec4(v, 1.0f)); }

// A camera on +z looking at the origin, 5 units away.
SceneState front_state() {
  SceneState s;
  s.framebuffer_size = {800, 600};
  s.window_size = {800, 600};
  s.viewport = {0.0f, 0.0f, 800.0f, 600.0f};
  s.camera.eye = {0.0f, 0.0f, 5.0f};
  s.camera.view = glm::lookAt(s.camera.eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  s.camera.projection = glm::perspective(0.6f, 800.0f / 600.0f, 0.1f, 100.0f);
  return s;
}

SceneDrawParams compute(const SceneState& s, const ViewerSettings& settings = {}) {
  SceneDrawParams p;
  compute_scene_params(s, settings, p);
  return p;
}

TEST(SceneParams, TurningTheObjectSendsTheOrientationAndTheCamerasView) {
  SceneState s = front_state();
  s.orientation = turn_deg(90.0f, {0.0f, 1.0f, 0.0f});
  s.pivot = {1.0f, 2.0f, 3.0f};
  const SceneDrawParams p = compute(s);
  // 90 degrees about +y takes +x to -z (right-handed), about the pivot.
  expect_near(turned(p.model, s.pivot + glm::vec3(1.0f, 0.0f, 0.0f)), s.pivot + glm::vec3(0.0f, 0.0f, -1.0f));
  EXPECT_EQ(p.model.view, s.camera.view);
  EXPECT_EQ(p.model.projection, s.camera.projection);
  expect_near(p.model.eye_world, {0.0f, 0.0f, 5.0f});
  // The light comes from the camera's upper left, in front: fixed to the camera, not to the model.
  expect_near(p.model.light_dir_world, glm::normalize(glm::vec3(-0.45f, 0.65f, 0.6f)));
  EXPECT_TRUE(p.model.pbr);
}

TEST(SceneParams, OrbitingTheCameraDrawsTheSamePictureWithTheLightTurnedAlong) {
  SceneState s = front_state();
  s.orientation = turn_deg(90.0f, {0.0f, 1.0f, 0.0f});
  const SceneDrawParams object = compute(s);
  ViewerSettings orbit;
  orbit.orbit_camera = true;
  const SceneDrawParams camera = compute(s, orbit);
  // The model keeps its own axes; the view carries the turn: every point lands where turning it does.
  EXPECT_EQ(camera.model.orientation, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  for (const glm::vec3 v : {glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.3f, -0.7f, 0.2f)})
    expect_near(through(camera.model.view, turned(camera.model, v)),
                through(object.model.view, turned(object.model, v)));
  // The eye seen from the model: turned by -90 degrees about +y, (0, 0, 5) is (-5, 0, 0).
  expect_near(camera.model.eye_world, {-5.0f, 0.0f, 0.0f});
  expect_near(camera.model.light_dir_world, glm::conjugate(s.orientation) * object.model.light_dir_world);
}

TEST(SceneParams, TheModelIsShownOnItsFrameAndTheFileCamerasAxesLightIt) {
  SceneState s = front_state();
  s.orientation = turn_deg(90.0f, {0.0f, 0.0f, 1.0f});
  s.model_frame = turn_deg(90.0f, {1.0f, 0.0f, 0.0f});
  const SceneDrawParams p = compute(s);
  // The frame first (+y to +z), then the orientation (+z stays).
  expect_near(turned(p.model, {0.0f, 1.0f, 0.0f}), {0.0f, 0.0f, 1.0f});
  s.file_camera_rotation = turn_deg(180.0f, {0.0f, 1.0f, 0.0f});  // looking from behind
  const SceneDrawParams behind = compute(s);
  const glm::vec3 l = glm::normalize(glm::vec3(-0.45f, 0.65f, 0.6f));
  expect_near(behind.model.light_dir_world, {-l.x, l.y, -l.z});
}

// Where a point lands on screen, in normalised device coordinates (x, y).
glm::vec2 ndc(const glm::mat4& projection, const glm::mat4& view, glm::vec3 v) {
  const glm::vec4 c = projection * view * glm::vec4(v, 1.0f);
  return glm::vec2(c) / c.w;
}

TEST(SceneParams, GhostsSideBySideAreTurnedShrunkAndSeenFromInFrontInTheirCells) {
  SceneState s = front_state();
  s.pivot = {0.0f, 1.0f, 0.0f};
  s.orientation = turn_deg(30.0f, {1.0f, 0.0f, 0.0f});  // the model's own turn does not reach the ghosts
  const std::vector<GhostCopy> ghosts = {{turn_deg(90.0f, {0.0f, 0.0f, 1.0f}), {2.0f, 0.0f, 0.0f}, 0.5f},
                                         {glm::quat(1.0f, 0.0f, 0.0f, 0.0f), {-2.0f, 1.5f, 0.0f}, 0.5f}};
  s.ghosts = &ghosts;
  s.hide_model = true;  // the comparison strips replace the model
  const SceneDrawParams p = compute(s);
  EXPECT_FALSE(p.draws_model);
  ASSERT_EQ(p.ghosts.size(), 2u);
  const glm::mat4& P = s.camera.projection;
  const glm::mat4& V = s.camera.view;
  // Each ghost's pivot lands where pivot + offset does: the centre of its cell.
  for (std::size_t i = 0; i < ghosts.size(); ++i) {
    const glm::vec2 centre = ndc(p.ghosts[i].projection, p.ghosts[i].view, turned(p.ghosts[i], s.pivot));
    const glm::vec2 cell = ndc(P, V, s.pivot + ghosts[i].offset);
    EXPECT_NEAR(centre.x, cell.x, 1e-5f);
    EXPECT_NEAR(centre.y, cell.y, 1e-5f);
  }
  // Around that centre, each looks as the copy at the pivot looks around the pivot, from straight in front:
  // the first's tip +x turned to +y and halved, the second's halved only (whatever its row).
  const glm::vec3 tip = s.pivot + glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 seen[] = {s.pivot + glm::vec3(0.0f, 0.5f, 0.0f), s.pivot + glm::vec3(0.5f, 0.0f, 0.0f)};
  for (std::size_t i = 0; i < ghosts.size(); ++i) {
    const glm::vec2 from_centre =
        ndc(p.ghosts[i].projection, p.ghosts[i].view, turned(p.ghosts[i], tip)) - ndc(P, V, s.pivot + ghosts[i].offset);
    const glm::vec2 at_pivot = ndc(P, V, seen[i]) - ndc(P, V, s.pivot);
    EXPECT_NEAR(from_centre.x, at_pivot.x, 1e-5f) << "ghost " << i;
    EXPECT_NEAR(from_centre.y, at_pivot.y, 1e-5f) << "ghost " << i;
  }
  EXPECT_EQ(p.ghosts[1].axis_rotation, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
}

TEST(SceneParams, FlatShadingReachesTheModelAndRingsAreAlwaysFlat) {
  SceneState s = front_state();
  const std::vector<SceneRing> rings = {
      {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 2.0f, {1.0f, 0.0f, 0.0f, 1.0f}},
      {{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}, 1.0f, {0.0f, 1.0f, 0.0f, 1.0f}},   // no plane
      {{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 0.0f, {0.0f, 0.0f, 1.0f, 1.0f}}};  // no radius
  s.rings = &rings;
  const SceneDrawParams pbr = compute(s);
  EXPECT_TRUE(pbr.model.pbr);
  ASSERT_EQ(pbr.rings.size(), 1u) << "a ring without a plane or a radius is not drawn";
  EXPECT_FALSE(pbr.rings[0].params.pbr);
  // The unit torus in the xy plane, radius 2: its point (1, 0, 0) lands at (2, 0, 0).
  expect_near(through(pbr.rings[0].params.view, turned(pbr.rings[0].params, {1.0f, 0.0f, 0.0f})),
              through(s.camera.view, {2.0f, 0.0f, 0.0f}));
  ViewerSettings flat;
  flat.shading = Shading::flat;
  EXPECT_FALSE(compute(s, flat).model.pbr);
}

TEST(SceneParams, TheViewportInPixelsOfAReducedLayerAndOfAHiDpiFramebuffer) {
  SceneState s = front_state();
  s.window_size = {400, 300};  // a 2x framebuffer
  s.viewport = {100.0f, 50.0f, 200.0f, 100.0f};
  s.quality.scale = 0.5f;
  const SceneDrawParams p = compute(s);
  EXPECT_EQ(p.layer_size, glm::ivec2(400, 300));
  // GL's origin: the viewport's bottom edge is 150 window units down, 300 pixels above the bottom.
  EXPECT_EQ(p.view_on_screen, (PixelRect{200, 300, 400, 200}));
  EXPECT_EQ(p.view_px, (PixelRect{100, 150, 200, 100}));
  EXPECT_FLOAT_EQ(p.line_width_px, 1.0f);  // 2 pixels at half the resolution, never under one
  s.quality.scale = 0.2f;                  // under the smallest scale
  const SceneDrawParams smallest = compute(s);
  EXPECT_FLOAT_EQ(smallest.scale, InteractiveQuality::kMinScale);
  EXPECT_EQ(smallest.layer_size, glm::ivec2(280, 210));
  // The overlay's window units span the viewport: its top-left corner is clip (-1, 1).
  const glm::vec4 corner = p.overlay_to_clip * glm::vec4(100.0f, 50.0f, 0.0f, 1.0f);
  EXPECT_NEAR(corner.x, -1.0f, 1e-6f);
  EXPECT_NEAR(corner.y, 1.0f, 1e-6f);
  s.window_size = {1, 300};
  EXPECT_FALSE(compute(s).shows_scene()) << "a window a pixel wide shows only the background";
}

TEST(SceneParams, TheArbitraryAxisComesAsAMatrixWhenAskedAndItsLineSpansTheModel) {
  SceneState s = front_state();
  s.model_radius = 2.0f;
  ViewerSettings settings;
  settings.axis_demo.enabled = true;
  settings.axis_demo.direction = {0.0f, 3.0f, 0.0f};
  settings.axis_demo.point = {1.0f, 0.0f, 0.0f};
  const SceneDrawParams quaternion = compute(s, settings);
  EXPECT_FALSE(quaternion.model.axis_as_matrix);
  ASSERT_EQ(quaternion.axis_lines.vertices.size(), 2u);
  expect_near(quaternion.axis_lines.vertices[0].position, {1.0f, -3.2f, 0.0f});  // 1.6 radii each way
  settings.axis_demo.shader_form = AxisShaderForm::matrix;
  EXPECT_TRUE(compute(s, settings).model.axis_as_matrix);
}

// --- The key ---

// A parameter set with something in every list, so that a change in a list's element shows.
SceneDrawParams busy_params() {
  SceneState s = front_state();
  static const std::vector<GhostCopy> ghosts = {{glm::quat(1.0f, 0.0f, 0.0f, 0.0f), {1.0f, 0.0f, 0.0f}, 0.5f}};
  static const std::vector<SceneRing> rings = {{}};
  static const LineBatch lines = {
      {{{0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f, 1.0f}}, {{1.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f, 1.0f}}}};
  s.ghosts = &ghosts;
  s.rings = &rings;
  s.world_lines = &lines;
  s.overlay_lines = &lines;
  ViewerSettings settings;
  settings.axis_demo.enabled = true;
  return compute(s, settings);
}

template <typename T>
using Mutators = std::vector<std::function<void(T&)>>;

glm::mat4 nudged(glm::mat4 m) {
  m[3][1] += 0.25f;
  return m;
}

// One per member of MeshDrawParams, in its order: the uniforms of one mesh draw.
const Mutators<MeshDrawParams>& uniform_mutators() {
  static const Mutators<MeshDrawParams> m = {
      [](MeshDrawParams& p) {
        p.orientation = turn_deg(1.0f, {0.0f, 1.0f, 0.0f});
      },
      [](MeshDrawParams& p) { p.pivot.x += 0.5f; },
      [](MeshDrawParams& p) {
        p.axis_rotation = turn_deg(1.0f, {1.0f, 0.0f, 0.0f});
      },
      [](MeshDrawParams& p) { p.axis_pivot.y += 0.5f; },
      [](MeshDrawParams& p) { p.axis_as_matrix = !p.axis_as_matrix; },
      [](MeshDrawParams& p) { p.axis_matrix = nudged(p.axis_matrix); },
      [](MeshDrawParams& p) { p.view = nudged(p.view); },
      [](MeshDrawParams& p) { p.projection = nudged(p.projection); },
      [](MeshDrawParams& p) { p.eye_world.z += 1.0f; },
      [](MeshDrawParams& p) { p.light_dir_world.x += 0.1f; },
      [](MeshDrawParams& p) { p.point_size += 1.0f; },
      [](MeshDrawParams& p) { p.pbr = !p.pbr; },
      [](MeshDrawParams& p) { p.rig_to_world[0][1] += 0.1f; },
  };
  return m;
}

// One per member of SceneDrawParams, in its order.
const Mutators<SceneDrawParams>& scene_mutators() {
  static const Mutators<SceneDrawParams> m = {
      [](SceneDrawParams& p) { p.framebuffer_size.x += 1; },
      [](SceneDrawParams& p) { p.layer_size.y += 1; },
      [](SceneDrawParams& p) { p.window_size.x += 1; },
      [](SceneDrawParams& p) { p.view.h += 1.0f; },
      [](SceneDrawParams& p) { p.view_px.w += 1; },
      [](SceneDrawParams& p) { p.view_on_screen.y += 1; },
      [](SceneDrawParams& p) { p.lod_level += 1; },
      [](SceneDrawParams& p) { p.samples = 4 - p.samples; },
      [](SceneDrawParams& p) { p.scale = 0.5f; },
      [](SceneDrawParams& p) { p.mesh_generation += 1; },
      [](SceneDrawParams& p) { p.background.g += 0.1f; },
      [](SceneDrawParams& p) { p.draws_model = !p.draws_model; },
      [](SceneDrawParams& p) { p.model.pbr = !p.model.pbr; },
      [](SceneDrawParams& p) {
        p.ghosts[0].orientation = turn_deg(2.0f, {0.0f, 0.0f, 1.0f});
      },
      [](SceneDrawParams& p) { p.rings[0].color.r = 0.5f; },
      [](SceneDrawParams& p) { p.axis_lines.vertices[1].position.x += 1.0f; },
      [](SceneDrawParams& p) { p.world_to_clip = nudged(p.world_to_clip); },
      [](SceneDrawParams& p) { p.world_lines.vertices[0].color.a = 0.5f; },
      [](SceneDrawParams& p) { p.overlay_to_clip = nudged(p.overlay_to_clip); },
      [](SceneDrawParams& p) { p.overlay_lines.vertices.pop_back(); },
      [](SceneDrawParams& p) { p.line_width_px += 1.0f; },
      [](SceneDrawParams& p) { p.overlay_width_px += 1.0f; },
  };
  return m;
}

TEST(SceneKey, ChangingAnyOneMemberOfTheDrawParametersChangesTheKey) {
  ASSERT_EQ(scene_mutators().size(), field_count<SceneDrawParams>())
      << "SceneDrawParams has a member without a mutator here: add one in its order";
  const SceneDrawParams base = busy_params();
  const std::uint64_t key = scene_key(base);
  for (std::size_t i = 0; i < scene_mutators().size(); ++i) {
    SceneDrawParams changed = base;
    scene_mutators()[i](changed);
    EXPECT_NE(scene_key(changed), key) << "member " << i << " of SceneDrawParams is not in the key";
  }
}

TEST(SceneKey, ChangingAnyOneShaderParameterOfTheModelOrAGhostChangesTheKey) {
  ASSERT_EQ(uniform_mutators().size(), field_count<MeshDrawParams>())
      << "MeshDrawParams has a member without a mutator here: add one in its order";
  const SceneDrawParams base = busy_params();
  const std::uint64_t key = scene_key(base);
  for (std::size_t i = 0; i < uniform_mutators().size(); ++i) {
    SceneDrawParams model = base, ghost = base, ring = base;
    uniform_mutators()[i](model.model);
    uniform_mutators()[i](ghost.ghosts[0]);
    uniform_mutators()[i](ring.rings[0].params);
    EXPECT_NE(scene_key(model), key) << "the model's parameter " << i << " is not in the key";
    EXPECT_NE(scene_key(ghost), key) << "a ghost's parameter " << i << " is not in the key";
    EXPECT_NE(scene_key(ring), key) << "a ring's parameter " << i << " is not in the key";
  }
}

TEST(SceneKey, TheSameStateGivesTheSameKey) {
  // Computed twice into different storage (a reused struct holds older list contents first).
  SceneDrawParams reused = busy_params();
  compute_scene_params(front_state(), ViewerSettings{}, reused);
  EXPECT_EQ(scene_key(reused), scene_key(compute(front_state())));
  EXPECT_EQ(scene_key(busy_params()), scene_key(busy_params()));
}

}  // namespace
}  // namespace qv
