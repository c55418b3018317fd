// closed_loop.h: the same circular drag in absolute and incremental mode, and what it leaves behind. The
// pointer starts on a circle around the ball's centre, goes once round it and is released where it
// started. Absolute drags depend only on the press and release points, so a closed loop returns to the
// start; incremental single-angle drags are path dependent and leave a net rotation about the view axis,
// which for the plain sphere (and Bell's sheet inside its seam, ρ < r/√2) is 2π(1 − √(1 − ρ²/r²)):
// the solid angle of the spherical cap the loop encloses (Henriksen, Sporring, Hornbæk, "Virtual
// Trackballs Revisited", IEEE TVCG 10(2), 2004). Angles in degrees at this edge.
#pragma once

#include "trackball/trackball_settings.h"

namespace qv {

struct ClosedLoop {
  double circle_radius = 0.5;  // ρ / r: the circle's radius in ball radii, in (0, 1)
  int steps = 720;             // pointer events round the circle (the drag's resolution)
};

// The net rotation (degrees) of the loop under `settings` with their mode replaced by `mode`; spin,
// snapping and the gain are the settings' own.
double closed_loop_net_rotation_deg(const TrackballSettings& settings, DragMode mode, const ClosedLoop& loop);

// 2π(1 − √(1 − ρ²)) in degrees for ρ = circle_radius: the incremental single-angle sphere's net rotation
// in the limit of infinitely many steps.
double incremental_circle_closed_form_deg(double circle_radius);

}  // namespace qv
