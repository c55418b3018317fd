#include "platform/glfw_window.h"

#include <cmath>

#include <algorithm>
#include <cstdio>

#include "platform/back_buffer_age.h"
#include "render/gl_loader.h"
// GLFW must not pull in the system GL header: GL is render's.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace qv {
namespace {

std::string& last_glfw_error() {
  static std::string error;
  return error;
}

void on_glfw_error(int code, const char* description) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " (GLFW error 0x%x)", code);
  last_glfw_error() = std::string(description) + buf;
}

Modifiers mods_from(int glfw_mods) {
  Modifiers m;
  m.shift = (glfw_mods & GLFW_MOD_SHIFT) != 0;
  m.ctrl = (glfw_mods & GLFW_MOD_CONTROL) != 0;
  m.alt = (glfw_mods & GLFW_MOD_ALT) != 0;
  return m;
}

std::string key_name(int key) {
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return std::string(1, static_cast<char>('a' + (key - GLFW_KEY_A)));
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return std::string(1, static_cast<char>('0' + (key - GLFW_KEY_0)));
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return "f" + std::to_string(1 + key - GLFW_KEY_F1);
  if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9) return "kp" + std::to_string(key - GLFW_KEY_KP_0);
  switch (key) {
    case GLFW_KEY_ESCAPE: return "escape";
    case GLFW_KEY_SPACE: return "space";
    case GLFW_KEY_ENTER: return "enter";
    case GLFW_KEY_TAB: return "tab";
    case GLFW_KEY_BACKSPACE: return "backspace";
    case GLFW_KEY_LEFT: return "left";
    case GLFW_KEY_RIGHT: return "right";
    case GLFW_KEY_UP: return "up";
    case GLFW_KEY_DOWN: return "down";
    case GLFW_KEY_HOME: return "home";
    case GLFW_KEY_PAGE_UP: return "pageup";
    case GLFW_KEY_PAGE_DOWN: return "pagedown";
    case GLFW_KEY_MINUS: return "minus";
    case GLFW_KEY_EQUAL: return "equal";
    case GLFW_KEY_PERIOD: return "period";
    case GLFW_KEY_SLASH: return "slash";
    default: return "";
  }
}

}  // namespace

void GlfwWindow::forward_key(int key, int scancode, int action, int mods) {
  // The UI's callback chains to the one it found installed, which is ours: do not take the event twice.
  forwarding_ = true;
  ui_key_callback_(window_, key, scancode, action, mods);
  forwarding_ = false;
}

void GlfwWindow::key_callback(GLFWwindow* w, int key, int scancode, int action, int mods) {
  GlfwWindow* s = self(w);
  if (s->forwarding_) return;
  if (s->ui_key_callback_) {
    const bool pressed_now =
        std::find(s->pressed_this_batch_.begin(), s->pressed_this_batch_.end(), key) != s->pressed_this_batch_.end();
    if (action == GLFW_RELEASE && pressed_now)
      s->held_releases_.push_back({key, scancode, mods});
    else
      s->forward_key(key, scancode, action, mods);
    if (action == GLFW_PRESS) s->pressed_this_batch_.push_back(key);
  }
  if (action == GLFW_RELEASE) return;
  std::string name = key_name(key);
  if (name.empty()) return;
  InputEvent e = s->make_event(InputEvent::Type::key);
  e.key = name;
  e.mods = mods_from(mods);
  s->events_.push_back(e);
}

void GlfwWindow::put_callbacks_in_front() {
  ui_key_callback_ = glfwSetKeyCallback(window_, key_callback);
  if (ui_key_callback_ == key_callback) ui_key_callback_ = nullptr;  // nothing was installed over ours
}

GlfwWindow* GlfwWindow::self(GLFWwindow* window) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window)); }

InputEvent GlfwWindow::make_event(InputEvent::Type type) const {
  InputEvent e;
  e.type = type;
  e.x = cursor_x_;
  e.y = cursor_y_;
  e.time_s = glfwGetTime();
  return e;
}

Expected<std::unique_ptr<GlfwWindow>> GlfwWindow::create(int width, int height, const std::string& title) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) return fail(ErrorKind::no_display, "cannot open a window: " + last_glfw_error());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // No multisampling here: the viewer draws its still frames multisampled offscreen and resolves them
  // (render/scene_layer.h), so interactive frames and the panels do not pay for samples they do not use.
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    return fail(ErrorKind::no_display, "cannot create an OpenGL 3.3 core window: " + last_glfw_error());
  }
  std::unique_ptr<GlfwWindow> result(new GlfwWindow());
  result->window_ = window;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  if (Expected<void> loaded = load_gl_functions(glfwGetProcAddress); !loaded) return fail(loaded.error());
  glfwSetWindowUserPointer(window, result.get());
  // The only query of the pointer: where it is before the first motion callback arrives.
  glfwGetCursorPos(window, &result->cursor_x_, &result->cursor_y_);

  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    GlfwWindow* s = self(w);
    InputEvent e = s->make_event(action == GLFW_PRESS ? InputEvent::Type::press : InputEvent::Type::release);
    e.button = button == GLFW_MOUSE_BUTTON_RIGHT    ? MouseButton::right
               : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::middle
                                                    : MouseButton::left;
    e.mods = mods_from(mods);
    s->events_.push_back(e);
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    GlfwWindow* s = self(w);
    s->cursor_x_ = x;
    s->cursor_y_ = y;
    s->events_.push_back(s->make_event(InputEvent::Type::move));
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    GlfwWindow* s = self(w);
    InputEvent e = s->make_event(InputEvent::Type::scroll);
    e.scroll_y = dy;
    s->events_.push_back(e);
  });
  glfwSetKeyCallback(window, key_callback);
  glfwSetDropCallback(window, [](GLFWwindow* w, int count, const char** paths) {
    if (count < 1) return;
    GlfwWindow* s = self(w);
    InputEvent e = s->make_event(InputEvent::Type::drop);
    e.text = paths[0];
    s->events_.push_back(e);
  });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { self(w)->refresh_requested_ = true; });
  glfwSetWindowSizeCallback(window, [](GLFWwindow* w, int width, int height) {
    GlfwWindow* s = self(w);
    InputEvent e = s->make_event(InputEvent::Type::resize);
    e.width = width;
    e.height = height;
    s->events_.push_back(e);
  });
  return result;
}

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

const std::vector<InputEvent>& GlfwWindow::wait_events(double timeout_s) {
  // The releases held back from the last batch reach the UI now, after it saw the press for a frame.
  for (const HeldKey& k : held_releases_) forward_key(k.key, k.scancode, GLFW_RELEASE, k.mods);
  if (!held_releases_.empty()) timeout_s = 0.0;
  held_releases_.clear();
  pressed_this_batch_.clear();
  if (timeout_s > 0.0)
    glfwWaitEventsTimeout(timeout_s);
  else
    glfwPollEvents();
  delivered_.swap(events_);
  events_.clear();
  return delivered_;
}

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_); }

bool GlfwWindow::take_refresh_request() {
  const bool requested = refresh_requested_;
  refresh_requested_ = false;
  return requested;
}
int GlfwWindow::back_buffer_age() const { return qv::back_buffer_age(window_); }

void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }
void GlfwWindow::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
double GlfwWindow::time_s() const { return glfwGetTime(); }

glm::ivec2 GlfwWindow::window_size() const {
  glm::ivec2 size;
  glfwGetWindowSize(window_, &size.x, &size.y);
  return size;
}

glm::ivec2 GlfwWindow::framebuffer_size() const {
  glm::ivec2 size;
  glfwGetFramebufferSize(window_, &size.x, &size.y);
  return size;
}

float GlfwWindow::ui_scale() const {
  float cx = 1.0f, cy = 1.0f;
  glfwGetWindowContentScale(window_, &cx, &cy);
  const glm::ivec2 w = window_size(), f = framebuffer_size();
  const float framebuffer_scale = w.x > 0 && f.x > 0 ? static_cast<float>(f.x) / static_cast<float>(w.x) : 1.0f;
  const float scale = cx / framebuffer_scale;
  return std::isfinite(scale) && scale > 0.0f ? scale : 1.0f;
}

}  // namespace qv
