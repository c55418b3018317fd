#include "platform/back_buffer_age.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

// GLFW's native X11 and GLX accessors, declared as glfw3native.h does: its own declarations need the
// Xrandr and GLX headers (GL headers belong to render/ only). A GLXWindow is an XID.
struct _XDisplay;
using XID = unsigned long;
extern "C" _XDisplay* glfwGetX11Display(void);
extern "C" XID glfwGetGLXWindow(GLFWwindow* window);

namespace qv {
namespace {

constexpr int kGlxBackBufferAgeExt = 0x20F4;  // GLX_BACK_BUFFER_AGE_EXT
using QueryDrawable = void (*)(_XDisplay*, XID, int, unsigned int*);

}  // namespace

int back_buffer_age(GLFWwindow* window) {
  static const bool has_extension = glfwExtensionSupported("GLX_EXT_buffer_age") == GLFW_TRUE;
  static const auto query = reinterpret_cast<QueryDrawable>(glfwGetProcAddress("glXQueryDrawable"));
  _XDisplay* display = glfwGetX11Display();
  if (!has_extension || !query || !display || !window) return 0;
  const XID drawable = glfwGetGLXWindow(window);
  if (!drawable) return 0;
  unsigned int age = 0;
  query(display, drawable, kGlxBackBufferAgeExt, &age);
  return static_cast<int>(age);
}

}  // namespace qv
