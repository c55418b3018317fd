// embed_pkgconfig: quatview's libraries found with pkg-config (see the Makefile): a rotation typed as
// text, shown as Euler angles, and a drag on the trackball, without a window.
#include <cstdio>

#include <quatview/rotation.h>
#include <quatview/trackball.h>

int main() {
  // The rotation maths: the text forms of `quatview rotation`, any of the 24 Euler conventions.
  const qv::Result<qv::Rotation> typed = qv::Rotation::parse("axis:1,2,2:60");
  if (!typed) {
    std::fprintf(stderr, "embed_pkgconfig: %s\n", typed.error().c_str());
    return 2;
  }
  const qv::Result<qv::Rotation::Euler> zxy = typed->euler("ZXY");
  std::printf("axis:1,2,2:60 is euler:ZXY:%g,%g,%g\n", glm::degrees(zxy->angles_rad.x), glm::degrees(zxy->angles_rad.y),
              glm::degrees(zxy->angles_rad.z));

  // The trackball: a slow drag to the right and down, released after a pause (no spin).
  qv::VirtualTrackball trackball;
  trackball.set_viewport({800.0f, 600.0f});
  std::printf("a drag in a 800x600 window (window units, y down; seconds)\n");
  const float path[][3] = {{400, 300, 0.0f}, {450, 320, 0.2f}, {500, 340, 0.4f}, {560, 380, 0.6f}};
  for (const auto& p : path) {
    const bool first = &p == &path[0];
    std::printf("  %-7s %g %g at %g\n", first ? "press" : "move", p[0], p[1], p[2]);
    if (first)
      trackball.press({p[0], p[1]}, p[2]);
    else
      trackball.move({p[0], p[1]}, p[2]);
  }
  std::printf("  %-7s %g %g at %g\n", "release", 560.0, 380.0, 1.0);
  trackball.release({560.0f, 380.0f}, 1.0);
  std::printf("orientation at 1 s: %s\n", trackball.rotation().spec().c_str());
  return 0;
}
