#include "hosts/headless_render.h"

#include <cstdio>
#include <cstring>
#include <future>
#include <memory>

#include <imgui.h>

#include "fileio/regular_file.h"
#include "hosts/imgui_layer.h"
#include "hosts/layout_report.h"
#include "platform/osmesa_context.h"
#include "render/frame_target.h"
#include "render/gl_errors.h"
#include "render/gl_loader.h"
#include "scripts/event_script.h"
#include "scripts/script_replay.h"
#include "scripts/state_json.h"
#include "text/printable.h"
#include "viewer/viewer.h"
#include "viewer/viewer_panels.h"

namespace qv {
namespace {

constexpr std::uint64_t kMaxIniBytes = 1 << 20;

// The whole panels file, opened once and checked on its descriptor (a FIFO or a device is refused, never
// waited on), at most kMaxIniBytes.
Expected<std::string> read_panels_ini(const std::string& path) {
  Expected<std::string> text = read_bounded_file(path, kMaxIniBytes);
  if (!text) return fail(ErrorKind::bad_input, "--panels " + quoted_printable(path) + ": " + text.error().message);
  return text;
}

}  // namespace

Expected<HeadlessPicture> render_headless(const std::string& model_path, const HeadlessOptions& options) {
  if (options.picture_every_s > 0.0 && options.ui)  // the panels would move the 3D viewport mid-replay
    return fail(ErrorKind::bad_input, "pictures during a replay are drawn without the panels");
  HeadlessPicture result;
  // The model loads on a second thread while this one opens OSMesa (dlopen of Mesa and LLVM, ~0.1 s),
  // makes the context and compiles the shaders: for a 1M-triangle model the two take about as long.
  // Errors are still reported in the order a sequential run gives: model, script, then OpenGL.
  std::future<Expected<LoadedModel>> loading =
      std::async(std::launch::async, [&model_path] { return load_model(model_path); });

  // The panels measure their contents in one frame and are placed by it in the next: the picture with
  // them is the last of a few frames.
  const int frames = options.ui ? 4 : 1;
  std::optional<EventScript> script;
  std::optional<Error> script_error;
  glm::ivec2 size = options.size;
  if (!options.script_path.empty()) {
    Expected<EventScript> parsed = read_event_script_file(options.script_path);
    if (parsed) {
      script = std::move(*parsed);
      // The script's window at its end is the picture, unless --size says otherwise.
      if (!options.size_given)
        for (const ScriptEvent& e : script->events) {
          if (e.kind == ScriptEvent::Kind::size) size = e.size;
          if (e.kind == ScriptEvent::Kind::input && e.input.type == InputEvent::Type::resize)
            size = {e.input.width, e.input.height};
        }
      // Refused before it runs when its picks and the pictures would draw too much.
      const std::size_t pictures = options.picture_every_s > 0.0
                                       ? pause_count(script->end_time_s(), options.picture_every_s)
                                   : options.turntable_pictures > 0 ? std::size_t(options.turntable_pictures)
                                                                    : 1;
      if (Expected<void> work =
              check_replay_work(*script, size, int(std::min<std::size_t>(pictures, 1u << 20)) * frames);
          !work)
        script_error = Error{ErrorKind::bad_input, options.script_path + ": " + work.error().message};
    } else {
      script_error = parsed.error();
    }
  }
  std::optional<Error> gl_error;
  // Declared in this order so that they die in the reverse one: GL objects before their context.
  std::unique_ptr<OsmesaContext> context;
  std::optional<Viewer> viewer;
  if (!script_error) {
    Expected<std::unique_ptr<OsmesaContext>> created = OsmesaContext::create(size.x, size.y);
    if (created) {
      context = std::move(*created);
      result.renderer = gl_renderer_string();
      viewer.emplace();
      if (Expected<void> ready = viewer->init_gl(); !ready) {
        gl_error = ready.error();
        viewer.reset();
      }
    } else {
      gl_error = created.error();
    }
  }

  Expected<LoadedModel> loaded = loading.get();
  if (!loaded) return fail(loaded.error());
  result.warnings = loaded->warnings;
  if (script_error) return fail(*script_error);
  if (gl_error) return fail(*gl_error);
  // The interactive frame's simplified levels are built as the window builds them, and waited for.
  viewer->set_builds_levels(options.interactive_frame);
  viewer->set_scene_layers(false);  // a still picture: straight into OSMesa's buffer
  viewer->set_model(std::move(loaded->mesh), model_path, loaded->warnings, loaded->summary);
  if (options.interactive_frame) {
    viewer->wait_for_levels();
    viewer->set_frame_quality(viewer->interactive_quality().coarsest());
  }
  viewer->settings().show_overlay = options.overlay;
  viewer->settings().shading = options.flat_shading ? Shading::flat : Shading::pbr;
  viewer->settings().show_panels = options.ui;
  viewer->camera_state().zoom = options.zoom;
  viewer->set_camera_angle(options.camera_angle);
  if (options.file_camera >= 0) {
    const auto& cameras = viewer->model_summary().cameras;
    if (size_t(options.file_camera) >= cameras.size() || !cameras[size_t(options.file_camera)].placed) {
      return fail(ErrorKind::bad_input, model_path + ": --camera " + std::to_string(options.file_camera) +
                                            ": the drawn scene has no such camera (" + std::to_string(cameras.size()) +
                                            " in the file; quatview info lists them)");
    }
    viewer->camera_state().file_camera = options.file_camera;
  }
  if (options.orientation) viewer->trackball().set_orientation(glm::quat(*options.orientation));

  std::string panels_ini;
  if (options.ui && !options.panels_ini_path.empty()) {
    Expected<std::string> read = read_panels_ini(options.panels_ini_path);
    if (!read) return fail(read.error());
    panels_ini = std::move(*read);
  }
  const float scale = options.content_scale == 2.0f ? 2.0f : 1.0f;
  viewer->settings().content_scale = scale;
  if (options.ui && !panels_fit(glm::vec2(size), scale)) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%dx%d is smaller than the panels need (%dx%d at content scale %g): the view alone",
                  size.x, size.y, static_cast<int>(kPanelsMinimum.x * scale),
                  static_cast<int>(kPanelsMinimum.y * scale), scale);
    result.warnings.push_back(buf);
  }

  // One picture of the viewer as it is at t_s, at the picture's size (the script's window size is put
  // back afterwards, so a picture in the middle of a replay changes nothing the script does next).
  ImGuiLayer ui;
  std::vector<ViewerCommand> panel_commands;  // none without input; ignored like a window that gets none
  const auto draw_picture = [&](double t_s) -> Expected<Image> {
    const glm::ivec2 script_window = viewer->window_size();
    for (int i = 0; i < frames; ++i) {  // the settled layout: see `frames`
      if (options.ui) {
        ui.begin_frame(size, glm::vec2(1.0f), 1.0f / 60.0f);
        draw_viewer_panels(*viewer, 0.0f, panel_commands);
        ui.end_frame();
      }
      viewer->frame(t_s, size, size);
      if (options.ui) ui.draw();
    }
    finish_frame();
    viewer->set_window_size(script_window);
    // With GL checks on (Debug builds, tests), a GL error fails the picture instead of passing unseen.
    if (std::vector<std::string> gl_errors = take_gl_errors(); !gl_errors.empty())
      return fail(ErrorKind::no_display, "OpenGL reported an error while drawing: " + gl_errors.front());
    // One pass: copy OSMesa's rows (bottom to top, GL's order) into the image top row first, instead of a
    // filled image, a memcpy and flip_rows, three passes over 4 MB at 1024x1024.
    const std::size_t row_bytes = static_cast<std::size_t>(size.x) * 4;
    Image image;
    image.width = size.x;
    image.height = size.y;
    image.rgba.resize(row_bytes * static_cast<std::size_t>(size.y));
    for (int y = 0; y < size.y; ++y)
      std::memcpy(image.rgba.data() + row_bytes * static_cast<std::size_t>(y),
                  context->pixels() + row_bytes * static_cast<std::size_t>(size.y - 1 - y), row_bytes);
    return image;
  };
  std::optional<Error> sequence_error;
  const auto hand_over = [&](int frame, const Expected<Image>& picture) {
    if (!picture)
      sequence_error = picture.error();
    else if (Expected<void> taken = options.on_picture(frame, *picture); !taken)
      sequence_error = taken.error();
    return !sequence_error;
  };

  double t_s = 0.0;
  viewer->set_window_size(size);  // until the script's own size line
  if (script) {
    ReplayObserver observer;
    if (options.trace)
      observer.after_event = [&](const ScriptEvent& e, const Viewer& v) {
        result.trace.push_back(trace_sample(e, v.trackball()));
      };
    if (options.picture_every_s > 0.0 && options.on_picture) {
      observer.pause_every_s = options.picture_every_s;
      observer.at_pause = [&](int k, double at_s, Viewer&) { return hand_over(k, draw_picture(at_s)); };
    }
    t_s = replay_event_script(*script, *viewer, size, observer);
    if (sequence_error) return fail(*sequence_error);
  }
  viewer->set_window_size(size);  // the picture's size, whatever the script resized to
  viewer->advance(t_s);

  if (options.ui) {
    if (Expected<void> ready = ui.init(nullptr, scale); !ready) return fail(ready.error());
  }
  if (options.ui && !panels_ini.empty()) {
    // Before the first frame, as the window's imgui.ini is: windows take their saved state when created.
    ui.register_panel_settings(&viewer->panel_state(), &viewer->settings().axis_demo);
    ImGui::LoadIniSettingsFromMemory(panels_ini.data(), panels_ini.size());
  }
  if (options.turntable_pictures > 0 && options.on_picture) {
    const glm::quat start = viewer->trackball().orientation();
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    for (int k = 0; k < options.turntable_pictures; ++k) {
      const double turn_rad = 2.0 * 3.14159265358979323846 * k / options.turntable_pictures;
      viewer->trackball().set_orientation(glm::angleAxis(static_cast<float>(turn_rad), up) * start);
      if (!hand_over(k, draw_picture(t_s))) return fail(*sequence_error);
    }
    viewer->trackball().set_orientation(start);  // STATE.json reports the state the turn started from
  } else if (!(options.picture_every_s > 0.0 && options.on_picture)) {
    Expected<Image> picture = draw_picture(t_s);
    if (!picture) return fail(picture.error());
    result.image = std::move(*picture);
  }
  // STATE.json after the frames: the ball is the one of the viewport the panels left.
  if (options.ui) result.layout = viewer->panel_state().panel_layout.layout;
  const LayoutReport layout = layout_report(*viewer);
  if (options.state) result.state_json = trackball_state_json(viewer->trackball(), t_s, options.ui ? &layout : nullptr);
  return result;
}

}  // namespace qv
