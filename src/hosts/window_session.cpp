#include "hosts/window_session.h"

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <iostream>

#include "fileio/atomic_file_set.h"
#include "fileio/desktop_folders.h"
#include "fileio/new_file.h"
#include "hosts/layout_report.h"
#include "image/png_io.h"
#include "render/gl_errors.h"
#include "render/read_pixels.h"
#include "scripts/state_json.h"
#include "text/printable.h"
#include "ui/model_panel.h"
#include "ui/panel_settings_ini.h"
#include "viewer/typing_filter.h"
#include "viewer/viewer_panels.h"

namespace qv {
namespace {

// "quatview-20261221-141503": the stem of a screenshot's or a recording's name (new_file.h adds -2, -3, ...
// within the same second).
std::string timestamped_stem() {
  std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string("quatview-") + buf;
}

}  // namespace

// --- WindowSession ---

WindowSession::WindowSession(const WindowOptions& options, GlfwWindow& window, ImGuiLayer& ui, Viewer& viewer)
    : options_(options), window_(window), ui_(ui), viewer_(viewer) {
  // Built once: a steady frame allocates nothing.
  panel_hooks_.begin_frame = [this](float dt) { ui_.begin_frame(pass_window_size_, pass_scale_, dt); };
  panel_hooks_.discard_frame = [this] { ui_.discard_frame(); };
  panel_hooks_.run = [this](const ViewerCommand& c) {
    const double now = window_.time_s();
    recorder_.record(c, now);
    viewer_.run(c, now);
  };
  // The window draws interactive frames while something moves, multisampled still frames at rest, and
  // the simplified levels the interactive frames use are built once the model is shown.
  viewer_.set_automatic_quality(true);
  viewer_.set_still_samples(kWindowStillSamples);
  viewer_.set_still_in_pieces(true);
  viewer_.set_builds_levels(true);
  viewer_.settings().interactive_frames = options_.interactive_frames;
  viewer_.set_camera_angle(options_.camera_angle);
  viewer_.panel_state().model.default_output_folder = default_pictures_folder(process_environment());
  if (!options_.record_path.empty())
    recorder_.start(window_.window_size(), viewer_.setting_values(), viewer_.settings().ball_follows_model,
                    window_.time_s());
}

double WindowSession::wait_timeout_s() const {
  // Idle: sleep in the event wait until input arrives (no redraw, no CPU); the timeout lets a status
  // message expire and --exit-after fire.
  if (viewer_.needs_redraw() || ui_involved_ || trailing_frame_ || viewer_.still_in_progress() || layers_wanted_)
    return 0.0;
  // Held still mid-drag: wake when the still frame falls due.
  const double now = window_.time_s();
  if (viewer_.still_frame_due(now)) return 0.0;
  if (const double at = viewer_.still_frame_at_s(); at >= 0.0) return std::clamp(at - now, 0.0, 0.25);
  return 0.25;
}

void WindowSession::handle(const InputEvent& e) {
  using T = InputEvent::Type;
  const bool pointer = e.type == T::press || e.type == T::move || e.type == T::release || e.type == T::scroll;
  const bool keyboard = e.type == T::key;
  const bool captured =
      (pointer && ui_.wants_mouse()) || (keyboard && panels_keep_key(e, ui_.wants_mouse(), ui_.wants_keyboard()));
  // The panels learn where the pointer is only in a frame: a hover may light a button or open a tooltip.
  // A move that drives a drag is the viewer's alone: it redraws only when the drag changed something.
  const bool drives_drag = e.type == T::move && (viewer_.trackball().dragging() || viewer_.panning());
  if (captured || (pointer && !drives_drag)) ui_involved_ = true;
  // A click or key the panels took may open, close or resize one: ImGui sizes it over a few frames.
  if (captured) settle_frames_ = std::max(settle_frames_, 3);
  input_this_turn_ = true;
  input_waits_.event(e);
  if (first_event_s_ < 0.0) first_event_s_ = e.time_s;
  if (pointer || keyboard) last_input_s_ = e.time_s;
  recorder_.record(e, captured);
  viewer_.handle(e, ui_.wants_mouse(), ui_.wants_keyboard());
}

bool WindowSession::needs_frame() {
  const double now = window_.time_s();
  frame_start_s_ = now;
  // The frame's one advance: time moves to now (status messages expire, a finished load arrives, a spin
  // turns) and this turn's frame, if one is drawn, shows that moment.
  viewer_.advance(now);
  quitting_ = quitting_ || window_.should_close() || (options_.exit_after_s > 0.0 && now >= options_.exit_after_s);
  // The window system lost the picture (mapped, uncovered): draw it again.
  exposed_ = window_.take_refresh_request();
  return viewer_.needs_redraw() || ui_involved_ || quitting_ || exposed_ || settle_frames_ > 0 || trailing_frame_ ||
         viewer_.still_frame_due(now);
}

void WindowSession::run_panels() {
  const glm::ivec2 window_size = window_.window_size(), fb_size = window_.framebuffer_size();
  const double now = window_.time_s();
  // Animation time: since the last drawn frame, capped so that the first frame after an idle wait does
  // not jump (closed-form spins use absolute time and are unaffected).
  const float dt = last_frame_s_ < 0.0 ? 0.0f : static_cast<float>(std::min(now - last_frame_s_, 0.1));
  last_frame_s_ = now;
  const glm::vec2 scale = window_size.x > 0 ? glm::vec2(fb_size) / glm::vec2(window_size) : glm::vec2(1.0f);
  viewer_.set_window_size(window_size);
  pass_window_size_ = window_size;
  pass_scale_ = scale;
  // Always one ImGui pass, even with the panels hidden: ImGui keeps its input state current.
  run_panel_pass(viewer_, dt, panel_hooks_, panel_commands_);
  ui_.end_frame();
  // The back buffer still holds the last frame (Mesa's software rasteriser under X, most drivers): the
  // frame repaints only what changed in the scene and the panels.
  viewer_.set_framebuffer_kept(kept_check_.before_frame(window_.back_buffer_age(), fb_size, exposed_), ui_.damage());
  // The panels placed the viewport (and the ball with it): a recording keeps it for the replay.
  const ScreenRect view = viewer_.viewport();
  recorder_.record_view({view.x, view.y, view.w, view.h}, viewer_.view_tilt(), now);
}

void WindowSession::draw_still_pieces() {
  if (viewer_.still_in_progress()) {
    viewer_.draw_still_pieces(FrameComposition::kPieceTargetMs);
  } else if (layers_wanted_) {
    layers_wanted_ = viewer_.prepare_layers(prepared_for_);  // one layer per idle turn
  }
}

void WindowSession::draw_view() {
  const glm::ivec2 fb_size = window_.framebuffer_size();
  viewer_.draw(fb_size);
  // After a frame at rest (the first, one after a resize, a model's first still frame, which sets where
  // its interactive frames start) the layers the next drag will draw into are checked, and prepared
  // while idle; a check that finds them all costs nothing.
  if (!viewer_.frame_quality().interactive) {
    prepared_for_ = fb_size;
    layers_wanted_ = true;
  }
}

void WindowSession::after_view() {
  requests_ = viewer_.take_requests();
  if (requests_.screenshot && !requests_.screenshot_with_panels) {
    viewer_.repaint_all(window_.framebuffer_size());  // the last frame's panels go too
    save_screenshot();
  }
}

void WindowSession::after_frame() {
  const double now = window_.time_s();
  kept_check_.before_swap(window_.framebuffer_size());
  if (requests_.toggle_recording) toggle_recording(now);
  if (requests_.screenshot && requests_.screenshot_with_panels) save_screenshot();
  // The last frame, written at exit together with the recording and STATE.json.
  if (quitting_ && !options_.screenshot_on_exit.empty()) exit_picture_ = read_window_pixels();
  if (viewer_.model_path() != title_model_ && viewer_.has_model()) {
    title_model_ = viewer_.model_path();
    window_.set_title("quatview - " + title_model_);
  }
}

void WindowSession::end_frame() {
  // With GL checks on (Debug builds, QUATVIEW_GL_CHECKS=1) the window says what went wrong, once per error.
  for (const std::string& gl_error : take_gl_errors())
    std::cerr << "quatview: OpenGL error: " << printable(gl_error, 1024) << "\n";
  // The readout: this frame's work, from its first event to the swap (shown next frame; idle waits
  // excluded). The event's time is its callback's, so the time it waited for this frame counts too.
  const double end_s = window_.time_s();
  const double start_s = first_event_s_ >= 0.0 ? std::min(first_event_s_, frame_start_s_) : frame_start_s_;
  const double frame_ms = (end_s - start_s) * 1000.0;
  viewer_.set_frame_ms(static_cast<float>(frame_ms));
  ++stats_.drawn;
  // A motion ends with its last event, or, when it went on by itself (a flick's spin), when it stopped.
  if (viewer_.frame_quality().interactive && viewer_.moving_by_itself()) moved_by_itself_s_ = frame_start_s_;
  const double motion_end_s = std::max(last_input_s_, moved_by_itself_s_);
  if (viewer_.scene_drawn()) {
    if (viewer_.frame_quality().interactive) {
      stats_.interactive.add(frame_ms);
      viewer_.interactive_quality().report_interactive(frame_ms);
      motion_since_still_ = true;
    } else {
      // A still frame finished in pieces between frames took their time as well.
      const double still_ms = frame_ms + viewer_.frame_composition().shown_pieces_ms();
      stats_.still.add(still_ms);
      viewer_.interactive_quality().report_still(still_ms);
      if (viewer_.in_motion(frame_start_s_)) {
        motion_since_still_ = true;  // interactive frames are off: still frames while it moves
      } else {
        if (motion_since_still_ && motion_end_s >= 0.0) stats_.still_after_input.add((end_s - motion_end_s) * 1000.0);
        motion_since_still_ = false;
      }
    }
  } else if (!viewer_.frame_quality().interactive && motion_since_still_ && !viewer_.still_in_progress()) {
    // The interactive picture already was the still one (a small model): it counts as shown now (a still
    // frame in pieces counts when the frame that shows it is drawn, above).
    if (motion_end_s >= 0.0) stats_.still_after_input.add((end_s - motion_end_s) * 1000.0);
    motion_since_still_ = false;
  }
  first_event_s_ = -1.0;
  // ImGui settles hover and layout over one more frame after input it took.
  if (ui_involved_) viewer_.mark_dirty();
  ui_involved_ = false;
  // With Mesa's software rasteriser under X a swapped picture reaches the screen only with the next swap
  // (measured under Xvfb: the last move of a drag stayed unseen until the pointer moved again). After a
  // frame that handled input, one more frame of the same picture puts the last change on screen.
  trailing_frame_ = input_this_turn_ || viewer_.scene_drawn();
  input_this_turn_ = false;
  if (settle_frames_ > 0) --settle_frames_;
  // A quit request ends the loop after one more frame, so that frame is the one --screenshot-on-exit keeps.
  if (quitting_) running_ = false;
  if (requests_.quit) quitting_ = true;
}

void WindowSession::toggle_recording(double now) {
  // --record names the session's one recording, from the first event to the exit: F9 neither ends it
  // nor starts a second one beside it.
  if (!options_.record_path.empty()) {
    viewer_.set_status("recording the whole session to " + printable(options_.record_path, 200) +
                       " (--record); it is written at exit");
    return;
  }
  if (!recorder_.recording()) {
    recorder_.start(window_.window_size(), viewer_.setting_values(), viewer_.settings().ball_follows_model, now);
    viewer_.set_status("recording events (F9 stops)");
    return;
  }
  EventScript script = recorder_.stop(now);
  const Expected<std::string> written =
      write_new_file(output_folder_in_use(viewer_.panel_state().model), timestamped_stem(), ".jsonl",
                     format_event_script(script), "the recording");
  viewer_.set_status(written ? "recorded " + std::to_string(script.events.size()) + " events to " + *written
                             : written.error().message);
}

Image WindowSession::read_window_pixels() const {
  const glm::ivec2 size = window_.framebuffer_size();
  Image image;
  image.width = size.x;
  image.height = size.y;
  read_framebuffer_rgba(size.x, size.y, image.rgba);
  return image;
}

void WindowSession::save_screenshot() {
  const Image image = read_window_pixels();
  if (image.rgba.empty()) {
    viewer_.set_status("screenshot skipped: the window has no pixels (minimised?)");
    return;
  }
  Expected<std::string> written = png_bytes(image);
  if (written)
    written = write_new_file(output_folder_in_use(viewer_.panel_state().model), timestamped_stem(), ".png", *written,
                             "the screenshot");
  viewer_.set_status(written ? "saved " + *written : written.error().message);
}

FrameReport WindowSession::frame_report() const {
  FrameReport report = stats_.report();
  report.input_wait = input_waits_.gaps().report();
  return report;
}

int WindowSession::finish(std::ostream& err) {
  const double now = window_.time_s();
  // The outputs the command line named are placed together, or none of them (atomic_file_set.h).
  AtomicFileSet files;
  Expected<void> written;
  if (!options_.record_path.empty() && recorder_.recording())
    written = files.add(options_.record_path, format_event_script(recorder_.stop(now)), "the recording");
  if (written && !options_.state_out_path.empty()) {
    const LayoutReport layout = layout_report(viewer_);
    const FrameReport frames = frame_report();
    written = files.add(options_.state_out_path, trackball_state_json(viewer_.trackball(), now, &layout, &frames),
                        "STATE.json");
  }
  if (written && !options_.screenshot_on_exit.empty()) {
    const Expected<std::string> png = png_bytes(exit_picture_);
    written = png ? files.add(options_.screenshot_on_exit, *png, "PNG")
                  : fail(ErrorKind::cannot_write, "cannot write PNG " + quoted_printable(options_.screenshot_on_exit) +
                                                      ": " + png.error().message);
  }
  if (written) written = files.commit();
  if (written) return 0;
  err << "quatview: " << printable(written.error().message, 1024) << "\n";
  return exit_code_of(written.error().kind);
}

}  // namespace qv
