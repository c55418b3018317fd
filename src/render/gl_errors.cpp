#include "render/gl_errors.h"

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <glad/gl.h>

namespace qv {
namespace {

constexpr std::size_t kMaxKept = 64;  // a window repeating one error each frame must not grow without end

struct ErrorLog {
  std::mutex mutex;
  std::vector<std::string> errors;
  std::size_t dropped = 0;
  std::atomic<bool> forced_on{false};
  std::atomic<bool> callback_installed{false};  // in the current context: glGetError then only clears flags
};

ErrorLog& log() {
  static ErrorLog l;
  return l;
}

void record(std::string text) {
  ErrorLog& l = log();
  std::lock_guard<std::mutex> lock(l.mutex);
  if (l.errors.size() < kMaxKept)
    l.errors.push_back(std::move(text));
  else
    ++l.dropped;
}

const char* error_name(GLenum code) {
  switch (code) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
  }
}

void GLAD_API_PTR on_debug_message(GLenum /*source*/, GLenum type, GLuint /*id*/, GLenum /*severity*/, GLsizei length,
                                   const GLchar* message, const void* /*user*/) {
  // Performance hints and driver notes are not errors; undefined behaviour is.
  if (type != GL_DEBUG_TYPE_ERROR && type != GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR) return;
  std::string text = length >= 0 ? std::string(message, static_cast<std::size_t>(length)) : std::string(message);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  record(text);
}

bool environment_asks() {
  const char* value = std::getenv("QUATVIEW_GL_CHECKS");
  return value && std::strcmp(value, "1") == 0;
}

}  // namespace

bool gl_checks_enabled() {
#ifndef NDEBUG
  constexpr bool kDebugBuild = true;
#else
  constexpr bool kDebugBuild = false;
#endif
  static const bool from_environment = environment_asks();
  return kDebugBuild || from_environment || log().forced_on.load(std::memory_order_relaxed);
}

void enable_gl_checks() { log().forced_on = true; }

std::vector<std::string> take_gl_errors() {
  ErrorLog& l = log();
  std::lock_guard<std::mutex> lock(l.mutex);
  std::vector<std::string> taken = std::move(l.errors);
  l.errors.clear();
  if (l.dropped > 0) taken.push_back("... and " + std::to_string(l.dropped) + " more GL error(s)");
  l.dropped = 0;
  return taken;
}

void check_gl_errors(const char* where) {
  if (!gl_checks_enabled()) return;
  const bool reported_by_callback = log().callback_installed;
  // GL keeps one flag per error kind; a bounded loop, since a lost context can return errors forever.
  for (int i = 0; i < 8; ++i) {
    GLenum code = glGetError();
    if (code == GL_NO_ERROR) break;
    if (!reported_by_callback) record(std::string(error_name(code)) + " " + where);
  }
}

bool gl_error_callback_installed() { return log().callback_installed; }

void install_gl_error_reports() {
  bool installed = false;
  if (gl_checks_enabled() && GLAD_GL_KHR_debug) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // the callback runs inside the failing call, on its thread
    glDebugMessageCallback(on_debug_message, nullptr);
    installed = true;
  }
  log().callback_installed = installed;
}

}  // namespace qv
