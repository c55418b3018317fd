// viewer_scene.cpp: the Viewer's scene drawing, whole (into the layer or straight into the framebuffer) or
// as the still frame in pieces between event polls (frame_composition.h). What is drawn comes from
// scene_params_ alone (scene_params.h). The pieces' order: the model's indices, each ghost's, then one
// index that stands for the rings and lines.
#include <algorithm>
#include <chrono>

#include "mesh/shapes.h"
#include "render/frame_target.h"
#include "viewer/viewer.h"

namespace qv {

void Viewer::draw_scene(bool into_layer) {
  const SceneDrawParams& s = scene_params_;
  SceneLayer* layer = into_layer ? &composition_.layer_to_draw(s.layer_size, s.samples) : nullptr;
  if (layer) layer->begin(s.layer_size, s.samples);
  begin_frame(s.layer_size, s.background);
  if (!s.shows_scene()) {
    pick_pending_ = false;
    if (layer) layer->end();
    return;
  }
  set_draw_region(s.view_px);
  const std::size_t model = s.draws_model ? MeshRenderer::index_count(gpu_mesh_, s.lod_level) : 0;
  draw_scene_content({0, model});
  if (pick_pending_) {  // the depth of the model alone, before the ghosts and lines
    resolve_pick(s.view_px, s.window_size, s.layer_size, s.model.projection * s.model.view);
    dirty_ = true;  // the next frame draws the still picture again, multisampled if it was
  }
  draw_scene_content({model, still_index_count() - model});
  reset_draw_region(s.layer_size);
  if (layer) layer->end();
}

std::size_t Viewer::still_index_count() const {
  const SceneDrawParams& s = scene_params_;
  const std::size_t n = MeshRenderer::index_count(gpu_mesh_, s.lod_level);
  return n * ((s.draws_model ? 1 : 0) + s.ghosts.size()) + 1;
}

void Viewer::draw_scene_content(const IndexRange& range) {
  const SceneDrawParams& s = scene_params_;
  const std::size_t n = MeshRenderer::index_count(gpu_mesh_, s.lod_level);
  const std::size_t end = range.first + range.count;
  std::size_t offset = 0;
  // The part of [offset, offset + n) in the range, as a range of one mesh draw.
  const auto part = [&](std::size_t at) -> IndexRange {
    const std::size_t first = std::clamp(range.first, at, at + n) - at, last = std::clamp(end, at, at + n) - at;
    return {first, last - first};
  };
  if (s.draws_model) {
    if (const IndexRange p = part(offset); p.count > 0) mesh_renderer_.draw(gpu_mesh_, s.model, s.lod_level, p);
    offset += n;
  }
  for (const MeshDrawParams& ghost : s.ghosts) {
    if (const IndexRange p = part(offset); p.count > 0) mesh_renderer_.draw(gpu_mesh_, ghost, s.lod_level, p);
    offset += n;
  }
  if (!(range.first <= offset && offset < end)) return;  // the last index: the rings and lines
  for (const RingDraw& ring : s.rings)
    if (const GpuMesh* mesh = ring_mesh(ring.color)) mesh_renderer_.draw(*mesh, ring.params);
  line_renderer_.draw(s.axis_lines, s.model.projection * s.model.view, false, s.line_width_px);
  line_renderer_.draw(s.world_lines, s.world_to_clip, false, s.line_width_px);
  line_renderer_.draw(s.overlay_lines, s.overlay_to_clip, false, s.overlay_width_px);
}

bool Viewer::prepare_layers(glm::ivec2 framebuffer_size) {
  if (!gl_ready_ || framebuffer_size.x <= 0 || framebuffer_size.y <= 0 || composition_.still_pending()) return false;
  const FrameQuality moving = interactive_quality_.interactive();
  // The interactive layer's size as compute_scene_params() makes it.
  const glm::ivec2 reduced =
      moving.scale < 1.0f ? glm::max(glm::ivec2(glm::ceil(glm::vec2(framebuffer_size) * moving.scale)), glm::ivec2(1))
                          : framebuffer_size;
  using Shape = FrameComposition::LayerShape;
  const std::vector<Shape> wanted = {{framebuffer_size, still_samples_},
                                     {framebuffer_size, still_samples_},
                                     {framebuffer_size, 0},
                                     {reduced, moving.samples}};
  return composition_.prepare_layer(wanted);
}

void Viewer::draw_still_pieces(double budget_ms, bool during_frame) {
  using Clock = std::chrono::steady_clock;
  using Step = FrameComposition::StillStep;
  const auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  const Clock::time_point start = Clock::now();
  const SceneDrawParams& s = scene_params_;
  SceneLayer& layer = composition_.still_layer();
  while (composition_.still_pending() && !composition_.still_complete()) {
    const Clock::time_point step_start = Clock::now();
    const Step step = composition_.next_step();
    const IndexRange piece = step == Step::draw ? composition_.next_piece() : IndexRange{0, 0};
    if (step == Step::clear) {
      layer.begin(s.layer_size, s.samples);
      begin_frame(s.layer_size, s.background);
    } else {
      layer.resume();
    }
    if (step == Step::draw && s.shows_scene()) {
      set_draw_region(s.view_px);
      draw_scene_content(piece);
      reset_draw_region(s.layer_size);
    }
    if (step == Step::resolve)
      layer.end();  // resolved: the layer is whole
    else
      layer.suspend();
    // The step's GL work done now, not at the next swap: its time is what it costs, and the next poll
    // does not wait on it.
    finish_frame();
    composition_.step_done(step, ms_since(step_start), piece);
    if (composition_.fixed_pieces() || ms_since(start) >= budget_ms) break;
  }
  if (composition_.still_complete()) {
    composition_.finish_still(during_frame);
    if (!during_frame) dirty_ = true;  // the next frame shows it (during a frame, this one does)
  }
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
