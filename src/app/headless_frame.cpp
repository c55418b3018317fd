#include "app/headless_frame.h"

#include <cstring>

#include "app/event_script.h"
#include "app/imgui_layer.h"
#include "app/trackball_replay.h"
#include "app/trackball_state_json.h"
#include "app/viewer.h"
#include "app/viewer_panels.h"
#include "platform/osmesa_context.h"
#include "render/gl_loader.h"

namespace qv {

HeadlessResult render_headless(const std::string& model_path, const HeadlessOptions& options) {
  HeadlessResult result;
  LoadResult loaded = load_model(model_path);
  if (!loaded.mesh) {
    result.error = loaded.error;
    result.exit_code = 2;
    return result;
  }
  result.warnings = loaded.warnings;

  std::optional<EventScript> script;
  glm::ivec2 size = options.size;
  if (!options.script_path.empty()) {
    EventScriptParseResult parsed = read_event_script_file(options.script_path);
    if (!parsed.script) {
      result.error = parsed.error;
      result.exit_code = 2;
      return result;
    }
    script = std::move(parsed.script);
    // The script's window is the picture, unless --size says otherwise.
    if (!options.size_given)
      for (const ScriptEvent& e : script->events)
        if (e.type == ScriptEventType::size) {
          size = e.size;
          break;
        }
  }
  std::string error;
  auto context = OsmesaContext::create(size.x, size.y, &error);
  if (!context) {
    result.error = error;
    result.exit_code = 1;
    return result;
  }
  result.renderer = gl_renderer_string();

  Viewer viewer;
  if (!viewer.init_gl(&error)) {
    result.error = error;
    result.exit_code = 1;
    return result;
  }
  viewer.set_model(std::move(*loaded.mesh), model_path, loaded.warnings, loaded.summary);
  viewer.settings().show_overlay = options.overlay;
  viewer.settings().show_panels = options.ui;
  viewer.camera_state().zoom = options.zoom;
  if (options.orientation) viewer.trackball().set_orientation(glm::quat(*options.orientation));
  double t_s = 0.0;
  if (script) {
    viewer.fit_trackball(size, false);
    t_s = apply_event_script(*script, viewer.trackball());
  }
  if (!options.state_out_path.empty() &&
      !write_trackball_state_file(options.state_out_path, viewer.trackball(), t_s, &error)) {
    result.error = error;
    result.exit_code = 2;
    return result;
  }

  ImGuiLayer ui;
  if (options.ui && !ui.init(nullptr, "", &error)) {
    result.error = error;
    result.exit_code = 1;
    return result;
  }
  // ImGui sizes auto-resizing windows from the previous frame's contents: draw a few frames and keep the
  // last, so the picture is the settled layout.
  const int frames = options.ui ? 3 : 1;
  for (int i = 0; i < frames; ++i) {
    viewer.frame(t_s, size, size);
    if (options.ui) {
      ui.begin_frame(size, glm::vec2(1.0f), 1.0f / 60.0f);
      draw_viewer_panels(viewer, 0.0f);
      ui.end_frame_and_draw();
    }
  }
  glFinish();

  result.image = make_image(size.x, size.y);
  std::memcpy(result.image.rgba.data(), context->pixels(), result.image.rgba.size());
  flip_rows(result.image);  // GL rows run bottom to top
  ui.shutdown();
  viewer.shutdown_gl();
  return result;
}

}  // namespace qv
