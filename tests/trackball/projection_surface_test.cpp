// Surfaces against their definitions: Bell's seam is C1 (same height r/sqrt(2), slope -1), the sphere's
// rim pull, and the 45-degree centre-to-seam arc.
#include "trackball/projection_surface.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "rotation_test_util.h"

namespace qv {
namespace {

constexpr float kR = 0.8f;  // the literature's radius

TEST(ProjectionSurface, BellSeamHeightIsRadiusOverRootTwoFromBothSides) {
  const float seam = kR / std::sqrt(2.0f);
  const float below = surface_height(ProjectionSurface::bell, std::nextafter(seam, 0.0f), kR);
  const float above = surface_height(ProjectionSurface::bell, std::nextafter(seam, 1.0f), kR);
  EXPECT_NEAR(below, seam, 1e-6f);
  EXPECT_NEAR(above, seam, 1e-6f);
}

TEST(ProjectionSurface, BellSeamSlopeIsMinusOneFromBothSidesButCurvatureJumps) {
  const double seam = kR / std::sqrt(2.0);
  const double h = 1e-3;
  auto z = [](double d) { return double(surface_height(ProjectionSurface::bell, float(d), kR)); };
  const double left_slope = (z(seam) - z(seam - h)) / h;
  const double right_slope = (z(seam + h) - z(seam)) / h;
  // Truncation error |z''| h / 2 = 2 sqrt(2) / r * h / 2 ~ 1.8e-3.
  EXPECT_NEAR(left_slope, -1.0, 4e-3);
  EXPECT_NEAR(right_slope, -1.0, 4e-3);
  // C1, not C2: z'' = -2 sqrt(2)/r on the sphere and +2 sqrt(2)/r on the hyperbola.
  const double hh = 1e-2;
  const double left_curv = (z(seam) - 2 * z(seam - hh) + z(seam - 2 * hh)) / (hh * hh);
  const double right_curv = (z(seam + 2 * hh) - 2 * z(seam + hh) + z(seam)) / (hh * hh);
  EXPECT_NEAR(left_curv, -2.0 * std::sqrt(2.0) / kR, 0.3);
  EXPECT_NEAR(right_curv, 2.0 * std::sqrt(2.0) / kR, 0.3);
}

TEST(ProjectionSurface, BellHasNoDeadZoneOutsideTheBall) {
  for (float d : {1.0f, 2.0f, 10.0f}) {
    const glm::vec3 p = project_to_surface(ProjectionSurface::bell, {d, 0.0f}, kR);
    EXPECT_FLOAT_EQ(p.x, d);  // the pointer is not pulled: motion keeps turning the model
    EXPECT_NEAR(p.z, kR * kR / (2 * d), 1e-6f);
    EXPECT_GT(p.z, 0.0f);
  }
}

TEST(ProjectionSurface, CentreToSeamIsFortyFiveDegrees) {
  const float seam = kR / std::sqrt(2.0f);
  const glm::vec3 c = project_to_surface(ProjectionSurface::bell, {0.0f, 0.0f}, kR);
  const glm::vec3 s = project_to_surface(ProjectionSurface::bell, {0.0f, seam}, kR);
  const double angle = std::atan2(glm::length(glm::cross(c, s)), glm::dot(c, s));
  EXPECT_NEAR(test::deg(angle), 45.0, 1e-4);
}

TEST(ProjectionSurface, SphereAndArcballPullOutsidePointsToTheRim) {
  for (ProjectionSurface surface : {ProjectionSurface::sphere, ProjectionSurface::arcball}) {
    const glm::vec3 inside = project_to_surface(surface, {0.3f, -0.4f}, 1.0f);
    EXPECT_NEAR(glm::length(inside), 1.0f, 1e-6f);
    EXPECT_NEAR(inside.z, std::sqrt(1.0f - 0.25f), 1e-6f);
    const glm::vec3 outside = project_to_surface(surface, {3.0f, 4.0f}, 1.0f);
    EXPECT_NEAR(outside.x, 0.6f, 1e-6f);
    EXPECT_NEAR(outside.y, 0.8f, 1e-6f);
    EXPECT_EQ(outside.z, 0.0f);
  }
}

TEST(ProjectionSurface, NonFiniteInputGivesTheFrontPoint) {
  const glm::vec3 p = project_to_surface(ProjectionSurface::bell, {NAN, 0.0f}, 1.0f);
  EXPECT_EQ(p, glm::vec3(0.0f, 0.0f, 1.0f));
}

}  // namespace
}  // namespace qv
