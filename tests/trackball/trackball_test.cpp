// The Trackball's checkable behaviours (Shoemake 1992, Bell 1988, Henriksen et al. 2004): direction, isotropy,
// Shoemake's loops, path (in)dependence and the incremental holonomy, drift, snapping, cancel, undo (the
// spin: trackball_spin_test.cpp).
#include "trackball/trackball.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "rotation_test_util.h"
#include "trackball/canonical_orientations.h"
#include "trackball_drag_util.h"

namespace qv {
namespace {

using test::deg;
using test::drag;
using test::make;
using test::rotation_angle;

constexpr double kPi = 3.14159265358979323846;

std::vector<glm::vec2> circle(glm::vec2 centre, float radius, int steps) {
  std::vector<glm::vec2> pts;
  for (int i = 0; i <= steps; ++i) {
    const double a = 2 * kPi * i / steps;
    pts.push_back(centre + radius * glm::vec2(std::cos(a), std::sin(a)));
  }
  pts.back() = pts.front();
  return pts;
}

// --- Direction and isotropy ---

TEST(Trackball, DraggingRightMovesTheFrontRightAndUpMovesItUp) {
  for (ProjectionSurface surface : {ProjectionSurface::sphere, ProjectionSurface::bell, ProjectionSurface::arcball}) {
    TrackballSettings s;
    s.surface = surface;
    Trackball tb = make({800, 600}, s);
    drag(tb, {{400, 300}, {450, 300}});
    const glm::vec3 front = tb.orientation() * glm::vec3(0, 0, 1);
    EXPECT_GT(front.x, 0.1f);
    EXPECT_NEAR(front.y, 0.0f, 1e-6f);
    Trackball up = make({800, 600}, s);
    drag(up, {{400, 300}, {400, 250}});  // window y grows downwards
    EXPECT_GT((up.orientation() * glm::vec3(0, 0, 1)).y, 0.1f);
  }
}

TEST(Trackball, EqualDragsGiveEqualAnglesOnAWideWindow) {
  Trackball h = make({1920, 1080});
  drag(h, {{960, 540}, {1060, 540}});
  Trackball v = make({1920, 1080});
  drag(v, {{960, 540}, {960, 640}});
  EXPECT_GT(rotation_angle(h.orientation()), 0.1);
  EXPECT_NEAR(rotation_angle(h.orientation()), rotation_angle(v.orientation()), 1e-6);

  // The ellipse option normalises by each side, so the same drags differ.
  TrackballSettings s;
  s.ball = BallShape::ellipse;
  Trackball eh = make({1920, 1080}, s), ev = make({1920, 1080}, s);
  drag(eh, {{960, 540}, {1060, 540}});
  drag(ev, {{960, 540}, {960, 640}});
  EXPECT_LT(rotation_angle(eh.orientation()), rotation_angle(ev.orientation()) - 0.05);
}

TEST(Trackball, TheDragAxisIsBornInCameraSpace) {
  // A camera turned a quarter turn about world y: an upward drag turns about the camera's -x axis,
  // which in the world is R * (-1, 0, 0).
  const glm::quat world_from_camera = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 1, 0));
  Trackball tb = make({800, 600});
  tb.set_camera_rotation(world_from_camera);
  drag(tb, {{400, 300}, {400, 250}});
  const glm::quat q = tb.orientation();
  const glm::vec3 axis = glm::normalize(glm::vec3(q.x, q.y, q.z));
  const glm::vec3 expected = world_from_camera * glm::vec3(-1, 0, 0);
  EXPECT_NEAR(glm::dot(axis, expected), 1.0f, 1e-6f);
}

// --- Shoemake's arcball ---

TEST(Trackball, ArcballCentreToRimIsHalfATurnAndRimToOppositeRimIsIdentity) {
  TrackballSettings s;
  s.surface = ProjectionSurface::arcball;
  Trackball tb = make({800, 600}, s);  // radius 0.8 * 300 = 240 px
  drag(tb, {{400, 300}, {640, 300}});
  EXPECT_NEAR(deg(rotation_angle(tb.orientation())), 180.0, 1e-3);
  Trackball rim = make({800, 600}, s);
  drag(rim, {{160, 300}, {640, 300}});
  ASSERT_TRUE(test::is_finite(rim.orientation()));
  EXPECT_NEAR(rotation_angle(rim.orientation()), 0.0, 1e-5);
}

TEST(Trackball, ArcballClosedLoopsReturnAndPerEventEqualsOneShot) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> x(0, 800), y(0, 600);
  TrackballSettings s;
  s.surface = ProjectionSurface::arcball;
  s.mode = DragMode::incremental;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<glm::vec2> path;
    for (int i = 0; i < 200; ++i) path.push_back({x(rng), y(rng)});
    Trackball stepped = make({800, 600}, s);
    drag(stepped, path);
    TrackballSettings one = s;
    one.mode = DragMode::absolute;
    Trackball shot = make({800, 600}, one);
    drag(shot, {path.front(), path.back()});
    ASSERT_LT(rotation_angle(stepped.orientation(), shot.orientation()), 1e-4) << trial;

    path.push_back(path.front());
    Trackball loop = make({800, 600}, s);
    drag(loop, path);
    ASSERT_LT(rotation_angle(loop.orientation()), 1e-4) << trial;
  }
}

// --- Path (in)dependence ---

TEST(Trackball, AbsoluteModeIsPathIndependent) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> x(-100, 900), y(-100, 700);
  for (ProjectionSurface surface : {ProjectionSurface::sphere, ProjectionSurface::bell, ProjectionSurface::arcball}) {
    TrackballSettings s;
    s.surface = surface;
    const glm::vec2 a(300, 200), b(520, 410);
    Trackball ref = make({800, 600}, s);
    drag(ref, {a, b});
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<glm::vec2> path{a};
      for (int i = 0; i < 50; ++i) path.push_back({x(rng), y(rng)});
      path.push_back(b);
      Trackball tb = make({800, 600}, s);
      drag(tb, path);
      ASSERT_EQ(tb.orientation(), ref.orientation());  // bit for bit: only the end points matter
    }
  }
}

TEST(Trackball, IncrementalCircleLeavesTheLiteratureHolonomy) {
  // Ball radius 0.8 of half of 1000 px = 400 px; a 100 px circle is rho/r = 0.2/0.8.
  TrackballSettings s;
  s.mode = DragMode::incremental;
  s.surface = ProjectionSurface::sphere;
  s.spin = false;
  Trackball tb = make({1000, 1000}, s);
  drag(tb, circle({500, 500}, 100, 3600));
  const double expected = 2 * kPi * (1 - std::sqrt(1 - 0.25 * 0.25));
  EXPECT_NEAR(deg(expected), 11.43, 0.01);
  EXPECT_NEAR(deg(rotation_angle(tb.orientation())), deg(expected), 0.01);
  // The loop starts and ends at the press point, so the net rotation fixes it: its axis is that point.
  const glm::quat q = tb.orientation();
  const glm::dvec3 axis = glm::normalize(glm::dvec3(q.x, q.y, q.z));
  const glm::dvec3 press_point(0.25, 0.0, std::sqrt(1 - 0.25 * 0.25));
  EXPECT_NEAR(std::fabs(glm::dot(axis, press_point)), 1.0, 1e-4);
}

// --- Drift and degenerate input ---

TEST(Trackball, AMillionIncrementsStayUnit) {
  TrackballSettings s;
  s.mode = DragMode::incremental;
  Trackball tb = make({800, 600}, s);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> step(-3.0f, 3.0f);
  glm::vec2 p(400, 300);
  tb.press(p, {}, 0.0);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    p = glm::clamp(p + glm::vec2(step(rng), step(rng)), glm::vec2(0), glm::vec2(800, 600));
    tb.move(p, i * 1e-3);
    if (i % 1000 == 0) worst = std::max(worst, test::norm_error(tb.orientation()));
  }
  worst = std::max(worst, test::norm_error(tb.orientation()));
  EXPECT_LE(worst, 1e-6);
}

TEST(Trackball, ZeroSizeWindowAndDegenerateDragsAreNoOps) {
  Trackball none;
  EXPECT_FALSE(none.press({10, 10}, {}, 0.0));
  EXPECT_FALSE(none.move({20, 20}, 0.1));
  EXPECT_FALSE(none.dragging());
  EXPECT_EQ(none.orientation(), glm::quat(1, 0, 0, 0));

  Trackball tb = make({800, 600});
  tb.press({400, 300}, {}, 0.0);
  EXPECT_FALSE(tb.move({400, 300}, 0.01));
  EXPECT_FALSE(tb.move({std::nextafter(400.0f, 500.0f), 300}, 0.02) && rotation_angle(tb.orientation()) > 1e-5);
  tb.move({NAN, 300}, 0.03);
  EXPECT_TRUE(test::is_finite(tb.orientation()));
}

// --- Snapping ---

TEST(Trackball, SnappedAxisIsExactlyACoordinateAxis) {
  TrackballSettings s;
  s.snap_deg = 10.0f;
  Trackball tb = make({800, 600}, s);
  drag(tb, {{400, 300}, {480, 310}});  // axis about 7 degrees from +y
  const glm::quat q = tb.orientation();
  EXPECT_EQ(q.x, 0.0f);
  EXPECT_EQ(q.z, 0.0f);
  EXPECT_GT(q.y, 0.0f);
  EXPECT_TRUE(tb.spinning());
  EXPECT_EQ(tb.spin_axis(), glm::vec3(0, 1, 0));

  TrackballSettings off;
  Trackball free = make({800, 600}, off);
  drag(free, {{400, 300}, {480, 310}});
  EXPECT_NE(free.orientation().x, 0.0f);
}

TEST(Trackball, ObjectFrameSnapsToTheModelsOwnAxes) {
  TrackballSettings s;
  s.snap_deg = 10.0f;
  s.frame = RotationFrame::object;
  Trackball tb = make({800, 600}, s);
  const glm::quat start = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 0, 1));  // model x = view y
  tb.set_orientation(start);
  drag(tb, {{400, 300}, {480, 310}});
  const glm::quat local = glm::conjugate(start) * tb.orientation();
  EXPECT_NEAR(local.y, 0.0f, 1e-7f);
  EXPECT_NEAR(local.z, 0.0f, 1e-7f);
  EXPECT_GT(std::fabs(local.x), 0.1f);
  EXPECT_EQ(std::fabs(tb.spin_axis().x), 1.0f);
}

TEST(Trackball, WithoutSnappingWorldAndObjectFramesAgree) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> x(0, 800), y(0, 600);
  for (DragMode mode : {DragMode::absolute, DragMode::incremental}) {
    TrackballSettings w, o;
    w.mode = o.mode = mode;
    o.frame = RotationFrame::object;
    Trackball tw = make({800, 600}, w), to = make({800, 600}, o);
    const glm::quat start = glm::normalize(glm::quat(0.3f, 0.5f, -0.2f, 0.7f));
    tw.set_orientation(start);
    to.set_orientation(start);
    std::vector<glm::vec2> path;
    for (int i = 0; i < 30; ++i) path.push_back({x(rng), y(rng)});
    drag(tw, path);
    drag(to, path);
    EXPECT_LT(rotation_angle(tw.orientation(), to.orientation()), 1e-5);
    EXPECT_GT(rotation_angle(start, tw.orientation()), 0.1);
  }
}

TEST(Trackball, ShiftConstrainsTheWholeDragToOneAxis) {
  Trackball tb = make({800, 600});
  // Pressed at (0.5, 0, 0.87) on the ball: the point lies on y's great circle (it is perpendicular to y),
  // so the whole drag turns about y, whatever the pointer does.
  drag(tb, {{520, 300}, {560, 200}, {600, 420}}, 0.0, PressOptions{true});
  const glm::quat q = tb.orientation();
  EXPECT_EQ(q.x, 0.0f);
  EXPECT_EQ(q.z, 0.0f);
  EXPECT_GT(rotation_angle(q), 0.05);
}

TEST(Trackball, SnapToCanonicalEndsExactlyThereAndUndoes) {
  TrackballSettings s;
  s.snap_duration_s = 0.2f;
  Trackball tb = make({800, 600}, s);
  const glm::quat start = glm::normalize(glm::quat(0.9f, 0.2f, 0.7f, -0.1f));
  tb.set_orientation(start);
  const glm::quat before = tb.orientation();
  const glm::quat target = nearest_canonical_orientation(start);
  tb.snap_to_nearest_canonical(1.0);
  EXPECT_TRUE(tb.snapping());
  tb.update(1.1);
  const double half = rotation_angle(start, tb.orientation());
  EXPECT_NEAR(half, 0.5 * rotation_angle(start, target), 1e-5);  // smoothstep(1/2) = 1/2, on the short arc
  EXPECT_LT(test::norm_error(tb.orientation()), 1e-6);
  tb.update(1.3);
  EXPECT_FALSE(tb.snapping());
  EXPECT_EQ(tb.orientation(), target);
  EXPECT_TRUE(tb.undo());
  EXPECT_EQ(tb.orientation(), before);
  EXPECT_TRUE(tb.redo());
  EXPECT_EQ(tb.orientation(), target);
}

// --- Cancel and undo ---

TEST(Trackball, CancelRestoresThePressOrientationBitForBit) {
  for (DragMode mode : {DragMode::absolute, DragMode::incremental}) {
    TrackballSettings s;
    s.mode = mode;
    Trackball tb = make({800, 600}, s);
    drag(tb, {{100, 100}, {300, 250}});
    tb.cancel();  // stop the spin
    const glm::quat before = tb.orientation();
    tb.press({400, 300}, {}, 1.0);
    for (int i = 0; i < 100; ++i) tb.move({400.0f + 3 * i, 300.0f - 2 * i}, 1.0 + i * 0.01);
    EXPECT_TRUE(tb.cancel());
    EXPECT_FALSE(tb.dragging());
    EXPECT_EQ(tb.orientation(), before);
    EXPECT_EQ(tb.undo_depth(), 1u);  // a cancelled drag is not an undo step
  }
}

TEST(Trackball, UndoAndRedoWholeDrags) {
  TrackballSettings s;
  s.spin = false;
  Trackball tb = make({800, 600}, s);
  drag(tb, {{400, 300}, {420, 300}, {450, 300}});
  const glm::quat after_first = tb.orientation();
  drag(tb, {{400, 300}, {400, 350}}, 1.0);
  const glm::quat after_second = tb.orientation();
  EXPECT_TRUE(tb.undo());
  EXPECT_EQ(tb.orientation(), after_first);
  EXPECT_TRUE(tb.undo());
  EXPECT_EQ(tb.orientation(), glm::quat(1, 0, 0, 0));
  EXPECT_FALSE(tb.undo());
  EXPECT_TRUE(tb.redo());
  EXPECT_TRUE(tb.redo());
  EXPECT_EQ(tb.orientation(), after_second);
  EXPECT_FALSE(tb.redo());
  tb.reset();
  EXPECT_EQ(tb.orientation(), glm::quat(1, 0, 0, 0));
  EXPECT_TRUE(tb.undo());
  EXPECT_EQ(tb.orientation(), after_second);
}

TEST(Trackball, OverlayShowsTheArcAndTheLockedAxis) {
  Trackball tb = make({800, 600});
  tb.press({400, 300}, PressOptions{true}, 0.0);
  tb.move({450, 300}, 0.01);
  const DragOverlay o = tb.drag_overlay();
  EXPECT_TRUE(o.active);
  EXPECT_TRUE(o.constrained);
  EXPECT_NEAR(glm::length(o.to), 1.0f, 1e-6f);
  EXPECT_EQ(o.from, glm::vec3(0, 0, 1));
  EXPECT_NEAR(
      std::fabs(glm::dot(o.axis_camera, glm::vec3(1, 0, 0))) + std::fabs(glm::dot(o.axis_camera, glm::vec3(0, 1, 0))),
      1.0f, 1e-6f);
  tb.release({450, 300}, 0.02);
  EXPECT_FALSE(tb.drag_overlay().active);
}

}  // namespace
}  // namespace qv
