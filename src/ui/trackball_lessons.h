// trackball_lessons.h: the Trackball panel's sections that follow the lecture (G. Zachmann, "Rotationen",
// Computer-Graphik I, University of Bremen): the lecture's trackball in one click (the plain sphere, the
// single angle, absolute drags, no spin); the closed loop (the same circular drag run in absolute and in
// incremental mode on the current settings, each net rotation shown beside the closed form
// 2π(1 − √(1 − ρ²/r²)) where it holds); and "skip the back-transform", the lecture's warning made
// visible: the drag axis left in camera coordinates, labelled as wrong, with the right rotation drawn
// beside the wrong one and the angle between them.
#pragma once

#include <glm/gtc/quaternion.hpp>

#include "trackball/closed_loop.h"
#include "trackball/trackball_settings.h"
#include "ui/panel_context.h"

namespace qv {

struct TrackballLessonState {
  ClosedLoop loop;
  // The last comparison, kept until the settings or the circle change (it replays 2 x steps events).
  bool computed = false;
  TrackballSettings computed_for;
  double computed_radius = 0.0;
  double absolute_deg = 0.0, incremental_deg = 0.0;
};

// Whether `s` is the lecture's trackball (the fields lecture_trackball_settings() sets).
bool is_lecture_trackball(const TrackballSettings& s);

// The closed-form net rotation for the settings, when it applies: the single angle on the sphere (any
// ρ < r) or on Bell's sheet inside its seam (ρ < r/√2), gain 1; otherwise a negative value.
double closed_loop_expected_deg(const TrackballSettings& s, double circle_radius);

// The sections, drawn inside the Trackball panel; edit `s` (the panel's copy) and return whether it
// changed. The comparison's copies go into out.ghosts while it has something to show.
bool draw_lecture_trackball_button(TrackballSettings& s);
void draw_closed_loop(const TrackballSettings& s, TrackballLessonState& state);
bool draw_back_transform_lesson(const PanelContext& context, TrackballSettings& s, PanelOutput& out);

}  // namespace qv
