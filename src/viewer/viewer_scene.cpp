// viewer_scene.cpp: the Viewer's scene drawing, into the layer or straight into the framebuffer. What is
// drawn comes from scene_params_ alone (scene_params.h).
#include "mesh/shapes.h"
#include "render/frame_target.h"
#include "viewer/viewer.h"

namespace qv {

void Viewer::draw_scene(bool into_layer) {
  const SceneDrawParams& s = scene_params_;
  if (into_layer) composition_.layer().begin(s.layer_size, s.samples);
  begin_frame(s.layer_size, s.background);
  if (!s.shows_scene()) {
    pick_pending_ = false;
    if (into_layer) composition_.layer().end();
    return;
  }
  set_draw_region(s.view_px);
  const glm::mat4 view_projection = s.model.projection * s.model.view;
  if (s.draws_model) mesh_renderer_.draw(gpu_mesh_, s.model, s.lod_level);
  if (pick_pending_) {  // the depth of the model alone, before the ghosts and lines
    resolve_pick(s.view_px, s.window_size, s.layer_size, view_projection);
    dirty_ = true;  // the next frame draws the still picture again, multisampled if it was
  }
  for (const MeshDrawParams& ghost : s.ghosts) mesh_renderer_.draw(gpu_mesh_, ghost, s.lod_level);
  for (const RingDraw& ring : s.rings)
    if (const GpuMesh* mesh = ring_mesh(ring.color)) mesh_renderer_.draw(*mesh, ring.params);
  line_renderer_.draw(s.axis_lines, view_projection, false, s.line_width_px);
  line_renderer_.draw(s.world_lines, s.world_to_clip, false, s.line_width_px);
  line_renderer_.draw(s.overlay_lines, s.overlay_to_clip, false, s.overlay_width_px);
  reset_draw_region(s.layer_size);
  if (into_layer) composition_.layer().end();
}

const GpuMesh* Viewer::ring_mesh(const glm::vec4& color) {
  // One torus per ring colour, uploaded when the colour first appears.
  constexpr float kTubeRatio = 0.035f;
  for (auto& [c, m] : ring_meshes_)
    if (c == color) return m.get();
  if (ring_meshes_.size() >= 16) return nullptr;  // a panel sending ever new colours must not grow this
  ring_meshes_.emplace_back(color, std::make_unique<GpuMesh>());
  ring_meshes_.back().second->upload(make_torus(kTubeRatio, 96, 12, color));
  return ring_meshes_.back().second.get();
}

}  // namespace qv
