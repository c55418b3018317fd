// The trackball lab against closed forms worked out here from the surfaces' definitions (not from the
// code under test): the sphere's centre-to-rim drag is 90 degrees and Shoemake's doubled one 180
// (Shoemake, Graphics Gems IV, 1994); absolute closed loops return to the start; the incremental
// single-angle circle of radius rho < r / sqrt(2) leaves 2 pi (1 - sqrt(1 - rho^2 / r^2)) about the view
// axis (Henriksen, Sporring, Hornbæk 2004); the rim jumps of 1-pixel steps across the silhouette.
#include "lab/trackball_lab.h"
#include "lab/lab_format.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

namespace qv {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;
// The lab's 800x800 window with ball radius 0.8: R = 0.8 * 400 = 320 px.
constexpr double kBallPx = 320.0;

LabResult lab(NamedPath path, float size, float radius = 0.8f) {
  const Expected<PointerPath> p = make_named_path(path, size, radius);
  EXPECT_TRUE(p.has_value());
  return run_trackball_lab(*p, radius);
}

const LabMeasures& variant(const LabResult& r, const std::string& name) {
  for (const LabMeasures& m : r.variants)
    if (m.variant.name == name) return m;
  ADD_FAILURE() << "no variant " << name;
  return r.variants.front();
}

double end_angle_deg(const LabMeasures& m) { return 2.0 * std::acos(std::min(1.0, std::fabs(double(m.end.w)))) * kDeg; }

// Bell's sheet at distance d (ball radii): the sphere inside d <= 1/sqrt(2), z = 1 / (2d) beyond.
double bell_height(double d) { return d <= 1.0 / std::sqrt(2.0) ? std::sqrt(1.0 - d * d) : 1.0 / (2.0 * d); }

TEST(TrackballLab, ListsEverySurfaceRuleAndModeAndTheTurntable) {
  const std::vector<LabVariant> v = lab_variants(0.8f);
  ASSERT_EQ(v.size(), 11u);  // sphere and Bell x single / doubled x absolute / incremental, arcball x 2, turntable
  EXPECT_EQ(v.front().name, "sphere single absolute");
  EXPECT_EQ(v.back().name, "turntable");
  for (const LabVariant& x : v) {
    EXPECT_FALSE(x.settings.spin) << x.name;
    EXPECT_FLOAT_EQ(x.settings.radius_fraction, 0.8f);
  }
}

TEST(TrackballLab, CentreToRimIsAQuarterTurnOnTheSphereAndAHalfTurnDoubled) {
  const LabResult r = lab(NamedPath::line, 0.8f);  // exactly the ball radius
  EXPECT_NEAR(end_angle_deg(variant(r, "sphere single absolute")), 90.0, 1e-3);
  EXPECT_NEAR(end_angle_deg(variant(r, "sphere single incremental")), 90.0, 1e-2);
  EXPECT_NEAR(end_angle_deg(variant(r, "arcball absolute")), 180.0, 1e-2);
  EXPECT_NEAR(end_angle_deg(variant(r, "sphere doubled absolute")), 180.0, 1e-2);
  // Bell's sheet at the rim: atan2(1, 1/2) = 63.43 degrees.
  EXPECT_NEAR(end_angle_deg(variant(r, "bell single absolute")), std::atan2(1.0, bell_height(1.0)) * kDeg, 1e-3);
  // The turntable: one radius is a quarter turn too.
  EXPECT_NEAR(end_angle_deg(variant(r, "turntable")), 90.0, 1e-3);
}

TEST(TrackballLab, FollowIsZeroForTheSphereAndTheArcAngleWhenDoubled) {
  const LabResult r = lab(NamedPath::line, 0.4f);  // to d = 0.5: asin(0.5) = 30 degrees on the sphere
  EXPECT_LT(variant(r, "sphere single absolute").follow_deg, 1e-2);
  EXPECT_NEAR(variant(r, "sphere doubled absolute").follow_deg, 30.0, 1e-2);
  EXPECT_NEAR(variant(r, "arcball absolute").follow_deg, 30.0, 1e-2);
  // The turntable turns 45 degrees for half a radius; the sphere point under the cursor is at 30.
  EXPECT_NEAR(variant(r, "turntable").follow_deg, 15.0, 1e-2);
}

TEST(TrackballLab, AbsoluteClosedLoopsReturnAndIncrementalSingleCirclesLeaveTheCap) {
  const LabResult r = lab(NamedPath::circle, 0.2f);  // rho / r = 0.25
  const double cap = 2.0 * kPi * (1.0 - std::sqrt(1.0 - 0.25 * 0.25)) * kDeg;
  ASSERT_NEAR(cap, 11.43, 0.005);
  for (const LabMeasures& m : r.variants) {
    ASSERT_TRUE(m.closed_loop_deg.has_value()) << m.variant.name;
    ASSERT_TRUE(m.roll_deg.has_value());
    if (m.variant.settings.mode != DragMode::incremental) {
      EXPECT_LT(*m.closed_loop_deg, 1e-2) << m.variant.name;
    }
  }
  for (const char* name : {"sphere single incremental", "bell single incremental"}) {
    const LabMeasures& m = variant(r, name);
    EXPECT_NEAR(*m.closed_loop_deg, cap, 0.05) << name;
    // The loop's rotation fixes the start point p0 = (0.25, 0, sqrt(1 - 0.25^2)), so its axis is p0; the
    // twist about the view axis of a turn by cap about p0 is 2 atan(tan(cap / 2) cos(angle(p0, z))).
    const double twist = 2.0 * std::atan(std::tan(cap / kDeg / 2.0) * std::sqrt(1.0 - 0.25 * 0.25)) * kDeg;
    EXPECT_NEAR(std::fabs(*m.roll_deg), twist, 0.05) << name;
  }
  // Shoemake's doubled rule composes exactly: incremental loops close too.
  EXPECT_LT(*variant(r, "arcball incremental").closed_loop_deg, 0.05);
  EXPECT_LT(*variant(r, "sphere doubled incremental").closed_loop_deg, 0.05);
}

TEST(TrackballLab, OpenPathsHaveNoClosedLoopOrRoll) {
  for (NamedPath p : {NamedPath::line, NamedPath::rim_crossing, NamedPath::spiral}) {
    const LabResult r = lab(p, 0.3f);
    EXPECT_FALSE(r.path.closed()) << name_of(p);
    EXPECT_FALSE(r.variants.front().closed_loop_deg.has_value());
    EXPECT_FALSE(r.variants.front().roll_deg.has_value());
  }
  EXPECT_TRUE(lab(NamedPath::loop_back, 0.3f).path.closed());
}

// 1-pixel steps from the centre across the rim at R = 320 px: the sphere's largest step is the last one
// inside, asin(1) - asin(319/320); outside the rim the point stays on it.
TEST(TrackballLab, RimJumpsAreTheLastStepOntoTheSilhouette) {
  const LabResult r = lab(NamedPath::rim_crossing, 0.2f);
  const double sphere = (kPi / 2 - std::asin((kBallPx - 1) / kBallPx)) * kDeg;
  ASSERT_NEAR(sphere, 4.53, 0.005);
  EXPECT_NEAR(variant(r, "sphere single absolute").rim_jump_deg, sphere, 1e-2);
  EXPECT_NEAR(variant(r, "sphere single incremental").rim_jump_deg, sphere, 1e-2);
  EXPECT_NEAR(variant(r, "arcball absolute").rim_jump_deg, 2 * sphere, 2e-2);
  double bell = 0.0;
  for (int d = 0; d < int(kBallPx * 1.25); ++d) {
    const double a0 = std::atan2(d / kBallPx, bell_height(d / kBallPx));
    const double a1 = std::atan2((d + 1) / kBallPx, bell_height((d + 1) / kBallPx));
    bell = std::max(bell, (a1 - a0) * kDeg);
  }
  EXPECT_NEAR(variant(r, "bell single absolute").rim_jump_deg, bell, 1e-2);
  EXPECT_LT(bell, sphere / 10.0);  // continuous: no jump at the silhouette
  EXPECT_NEAR(variant(r, "turntable").rim_jump_deg, 90.0 / kBallPx, 1e-3);
}

TEST(TrackballLab, AnglePerPixelAtTheCentreAndTheTurntablesHomogeneity) {
  const glm::vec2 window(800, 800), centre(400, 400);
  const std::vector<LabVariant> v = lab_variants(0.8f);
  const double sphere = std::asin(1.0 / kBallPx) * kDeg;  // a 1-pixel drag from the centre
  EXPECT_NEAR(angle_per_pixel_deg(v[0].settings, window, centre), sphere, 1e-4);
  EXPECT_NEAR(angle_per_pixel_deg(v[8].settings, window, centre), 2 * sphere, 2e-4);  // arcball absolute
  const LabResult r = lab(NamedPath::line, 0.3f);
  EXPECT_NEAR(variant(r, "turntable").homogeneity, 1.0, 1e-3);
  // Bell's sheet flattens the sphere's steep rim: it is the more homogeneous surface.
  EXPECT_LT(variant(r, "bell single absolute").homogeneity, variant(r, "sphere single absolute").homogeneity);
  EXPECT_GT(variant(r, "sphere single absolute").homogeneity, 2.0);
}

TEST(TrackballLab, RefusesBadSizesAndUnknownNames) {
  for (float bad : {0.0f, -0.5f, std::nanf(""), 11.0f}) {
    EXPECT_FALSE(make_named_path(NamedPath::circle, bad, 0.8f).has_value()) << bad;
    EXPECT_FALSE(make_named_path(NamedPath::circle, 0.2f, bad).has_value()) << bad;
  }
  EXPECT_FALSE(parse_named_path("square").has_value());
  for (const char* name : {"line", "circle", "loop-back", "rim-crossing", "spiral"})
    EXPECT_EQ(std::string(name_of(*parse_named_path(name))), name);
}

}  // namespace
}  // namespace qv

namespace qv {
namespace {

TEST(LabFormat, FixedDecimalsADashForNothingAndNoNegativeZero) {
  EXPECT_EQ(format_lab_value(std::nullopt, 2), "-");
  EXPECT_EQ(format_lab_value(11.4315, 2), "11.43");
  EXPECT_EQ(format_lab_value(-1e-9, 2), "0.00");
  EXPECT_EQ(format_lab_value(0.0, 3), "0.000");
  EXPECT_EQ(format_lab_value(-0.5, 1), "-0.5");
}

}  // namespace
}  // namespace qv
