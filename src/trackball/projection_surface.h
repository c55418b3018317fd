// projection_surface.h: where a pointer position lands on the virtual trackball.
// Coordinates are ball coordinates: origin at the ball centre, x right, y up, z towards the viewer (camera
// space), in units of the ball radius r (the Trackball passes r = 1; the functions take r so tests can use
// the literature's values). Sources: sphere with the outside pulled to the rim (Chen et al. 1988, and the
// silhouette rule of Shoemake's arcball, Graphics Gems IV, 1994); Bell's hyperbolic sheet (SGI trackball.c,
// 1988): z = sqrt(r^2 - d^2) for d <= r/sqrt(2), z = r^2 / (2d) beyond, which joins the sphere with the same
// height r/sqrt(2) and slope dz/dd = -1 at the seam (C1, not C2).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace qv {

enum class ProjectionSurface {
  sphere,   // the hemisphere; outside the silhouette the point is pulled to the rim (z = 0)
  bell,     // Bell's hyperbolic sheet beyond d = r/sqrt(2): no dead zone outside the ball
  arcball,  // Shoemake's arcball: the sphere's projection, and the doubled angle rule always
};

// Height of the surface above the view plane at distance d >= 0 from the ball centre (same units as r).
// For sphere and arcball it is 0 outside the silhouette (d > r).
float surface_height(ProjectionSurface surface, float d, float radius);

// The point of the surface under p (ball coordinates, y up). Sphere and arcball return a point of length
// r (outside the silhouette: p scaled onto the rim); bell returns (p, surface_height), which is longer
// than r beyond the seam. radius must be > 0; a non-finite p gives the ball's front point (0, 0, r).
glm::vec3 project_to_surface(ProjectionSurface surface, glm::vec2 p, float radius);

}  // namespace qv
