// embed_glfw: a cube turned by quatview's virtual trackball, in a GLFW window with OpenGL 1.1 (no loader
// needed). The trackball takes the pointer in window units (GLFW's cursor positions: origin top-left, y
// down) and times in seconds (glfwGetTime), and gives the cube's orientation as a unit quaternion.
//
//   embed_glfw              the window: drag with the left button (Shift: about one axis), flick to spin;
//                           Esc cancels the drag, U undoes, S snaps to the nearest axis-aligned view,
//                           R resets, Q quits
//   embed_glfw --headless   no window: a scripted flick fed to the trackball, then the orientation 1 s
//                           after the press (`quatview render --script` gives the same for the same drag)
#include <cstdio>
#include <cstring>
#include <vector>

#include <GLFW/glfw3.h>
#include <quatview/trackball.h>
#include <glm/gtc/type_ptr.hpp>

namespace {

// --- The scripted drag of --headless ---
struct PointerEvent {
  const char* kind;  // "press", "move", "release"
  glm::vec2 px;
  double t_s;
};

// A flick up and to the right from left of the centre: a press, 15 moves 1/60 s apart along a curve,
// the release while still moving (so the cube keeps spinning).
std::vector<PointerEvent> scripted_flick(glm::vec2 window) {
  std::vector<PointerEvent> events{{"press", {0.4f * window.x, 0.55f * window.y}, 0.0}};
  for (int i = 1; i <= 15; ++i) {
    const float u = i / 15.0f;
    events.push_back({"move", events[0].px + glm::vec2(160.0f * u, -90.0f * u * u), i / 60.0});
  }
  events.push_back({"release", events.back().px, events.back().t_s});
  return events;
}

int run_headless() {
  const glm::vec2 window(640.0f, 480.0f);
  qv::VirtualTrackball trackball;
  trackball.set_viewport(window);
  std::printf("quatview %s: a drag in a %gx%g window (window units, y down; seconds)\n", qv::library_version(),
              window.x, window.y);
  for (const PointerEvent& e : scripted_flick(window)) {
    std::printf("  %-7s %.9g %.9g at %.17g\n", e.kind, e.px.x, e.px.y, e.t_s);
    if (!std::strcmp(e.kind, "press")) trackball.press(e.px, e.t_s);
    if (!std::strcmp(e.kind, "move")) trackball.move(e.px, e.t_s);
    if (!std::strcmp(e.kind, "release")) trackball.release(e.px, e.t_s);
  }
  const double t_s = 1.0;
  trackball.update(t_s);
  const qv::Rotation r = trackball.rotation();
  const qv::Rotation::AxisAngle a = r.axis_angle();
  std::printf("spinning: %s\norientation at %g s: %s\n  = %.3f degrees about (%.4f, %.4f, %.4f)\n",
              trackball.spinning() ? "yes" : "no", t_s, r.spec().c_str(), glm::degrees(a.angle_rad), a.axis.x, a.axis.y,
              a.axis.z);
  return 0;
}

// --- The window ---
void draw_cube(const glm::quat& orientation, int width, int height) {
  glViewport(0, 0, width, height);
  glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = height > 0 ? double(width) / height : 1.0;
  glFrustum(-0.1 * aspect, 0.1 * aspect, -0.1, 0.1, 0.3, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glMultMatrixf(glm::value_ptr(glm::mat4_cast(orientation)));  // object to world: the trackball's output
  // Each face: its outward axis (0 x, 1 y, 2 z), its sign, its colour.
  static const struct {
    int axis;
    float sign, r, g, b;
  } faces[6] = {{0, 1, 0.9f, 0.3f, 0.3f},    {0, -1, 0.5f, 0.15f, 0.15f}, {1, 1, 0.3f, 0.9f, 0.3f},
                {1, -1, 0.15f, 0.5f, 0.15f}, {2, 1, 0.3f, 0.4f, 0.95f},   {2, -1, 0.15f, 0.2f, 0.5f}};
  glBegin(GL_QUADS);
  for (const auto& f : faces) {
    glColor3f(f.r, f.g, f.b);
    const int u = (f.axis + 1) % 3, v = (f.axis + 2) % 3;
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int c = 0; c < 4; ++c) {
      glm::vec3 p(0.0f);
      p[f.axis] = f.sign;
      p[u] = corners[c][0] * f.sign;  // counter-clockwise seen from outside
      p[v] = corners[c][1];
      glVertex3f(p.x, p.y, p.z);
    }
  }
  glEnd();
}

qv::VirtualTrackball& trackball_of(GLFWwindow* window) {
  return *static_cast<qv::VirtualTrackball*>(glfwGetWindowUserPointer(window));
}

glm::vec2 cursor(GLFWwindow* window) {
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window, &x, &y);
  return {float(x), float(y)};
}

void on_button(GLFWwindow* window, int button, int action, int mods) {
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  qv::VirtualTrackball& trackball = trackball_of(window);
  if (action == GLFW_PRESS)
    trackball.press(cursor(window), glfwGetTime(), {(mods & GLFW_MOD_SHIFT) != 0});
  else
    trackball.release(cursor(window), glfwGetTime());
}

void on_move(GLFWwindow* window, double x, double y) { trackball_of(window).move({float(x), float(y)}, glfwGetTime()); }

void on_key(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  qv::VirtualTrackball& trackball = trackball_of(window);
  if (key == GLFW_KEY_ESCAPE) trackball.cancel();
  if (key == GLFW_KEY_U) trackball.undo();
  if (key == GLFW_KEY_S) trackball.snap_to_nearest_canonical(glfwGetTime());
  if (key == GLFW_KEY_R) trackball.reset();
  if (key == GLFW_KEY_Q) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && !std::strcmp(argv[1], "--headless")) return run_headless();

  // 1. Window and GL context
  if (!glfwInit()) {
    std::fprintf(stderr, "embed_glfw: no display (try embed_glfw --headless)\n");
    return 1;
  }
  GLFWwindow* window = glfwCreateWindow(800, 600, "quatview trackball", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "embed_glfw: no OpenGL window\n");
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);

  // 2. Trackball, fed by GLFW's callbacks
  qv::VirtualTrackball trackball;
  glfwSetWindowUserPointer(window, &trackball);
  glfwSetMouseButtonCallback(window, on_button);
  glfwSetCursorPosCallback(window, on_move);
  glfwSetKeyCallback(window, on_key);

  // Main loop: the ball follows the window's size (window units), the framebuffer gets the pixels. At
  // rest the loop sleeps until the next event; while the cube spins or snaps it draws every frame.
  while (!glfwWindowShouldClose(window)) {
    int w = 0, h = 0, fb_w = 0, fb_h = 0;
    glfwGetWindowSize(window, &w, &h);
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    trackball.set_viewport({float(w), float(h)});
    trackball.update(glfwGetTime());
    draw_cube(trackball.orientation(), fb_w, fb_h);
    glfwSwapBuffers(window);
    if (trackball.spinning() || trackball.snapping())
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.5);
  }

  // Cleanup (reverse order)
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}
