// Tests of ui/gimbal_rings.h: the outer and inner rings align exactly at gimbal lock in every
// convention, and elsewhere their axes are apart by the hand-derived amount; the inner ring carries the
// orientation euler_to_quat builds.
#include "lessons/gimbal_rings.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "math/rotation_matrix.h"

namespace qv {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(GimbalRings, OuterAndInnerRingsAlignExactlyAtGimbalLockInAll24Conventions) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const EulerConvention& c : all_euler_conventions()) {
    for (double middle : c.is_proper() ? std::vector<double>{0.0, kPi} : std::vector<double>{0.5 * kPi, -0.5 * kPi}) {
      for (int i = 0; i < 20; ++i) {
        GimbalRings r = gimbal_rings({angle(rng), middle, angle(rng)}, c);
        EXPECT_NEAR(r.alignment, 1.0, 1e-12) << c.name() << " middle " << middle;
        EXPECT_NEAR(gimbal_lock_margin_rad(middle, c), 0.0, 1e-12) << c.name();
      }
    }
  }
}

TEST(GimbalRings, AwayFromLockTheAxesAreApartAsDerived) {
  // Intrinsic XYZ: axis 0 = x, axis 2 = Rx(a) Ry(b) z = Rx(a) (sin b, 0, cos b): dot with x = sin b.
  // Proper XYX: axis 2 = Rx(a) Ry(b) x = Rx(a) (cos b, 0, -sin b): dot with x = cos b. Every
  // convention is one of the two kinds up to relabelling the axes.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const EulerConvention& c : all_euler_conventions()) {
    for (double b : {0.3, 1.0, 1.2}) {
      double middle = c.is_proper() ? b : b - 0.5;
      GimbalRings r = gimbal_rings({angle(rng), middle, angle(rng)}, c);
      double expected = c.is_proper() ? std::abs(std::cos(middle)) : std::abs(std::sin(middle));
      EXPECT_NEAR(r.alignment, expected, 1e-12) << c.name();
      EXPECT_LT(r.alignment, 1.0 - 1e-3);
      // The middle ring is always perpendicular to both others.
      EXPECT_NEAR(glm::dot(r.rings[1].axis, r.rings[0].axis), 0.0, 1e-12);
      EXPECT_NEAR(glm::dot(r.rings[1].axis, r.rings[2].axis), 0.0, 1e-12);
    }
  }
}

TEST(GimbalRings, TheInnerRingCarriesTheEulerOrientation) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const EulerConvention& c : all_euler_conventions()) {
    glm::dvec3 angles(angle(rng), 0.4 * angle(rng), angle(rng));
    GimbalRings r = gimbal_rings(angles, c);
    glm::dmat3 m = quat_to_matrix(euler_to_quat(angles, c));
    const GimbalRing& inner = r.rings[2];
    int k = inner.axis_index;
    for (int row = 0; row < 3; ++row) {
      EXPECT_NEAR(inner.axis[row], m[k][row], 1e-12) << c.name();
      EXPECT_NEAR(inner.u[row], m[(k + 1) % 3][row], 1e-12) << c.name();
      EXPECT_NEAR(inner.v[row], m[(k + 2) % 3][row], 1e-12) << c.name();
    }
    // The outer ring turns about a fixed world axis.
    glm::dvec3 e(0.0);
    e[r.rings[0].axis_index] = 1.0;
    EXPECT_NEAR(glm::length(r.rings[0].axis - e), 0.0, 1e-12) << c.name();
  }
}

TEST(GimbalRings, LockMarginIsTheDistanceToTheSingularMiddleAngle) {
  EulerConvention tait = *parse_euler_convention("ZYX"), proper = *parse_euler_convention("ZXZ");
  EXPECT_NEAR(gimbal_lock_margin_rad(0.0, tait), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(gimbal_lock_margin_rad(0.5 * kPi - 0.1, tait), 0.1, 1e-12);
  EXPECT_NEAR(gimbal_lock_margin_rad(-0.5 * kPi + 0.2, tait), 0.2, 1e-12);
  EXPECT_NEAR(gimbal_lock_margin_rad(0.5 * kPi, proper), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(gimbal_lock_margin_rad(kPi - 0.05, proper), 0.05, 1e-12);
  EXPECT_NEAR(gimbal_lock_margin_rad(0.05, proper), 0.05, 1e-12);
}

TEST(GimbalRings, SegmentsLieOnTheRingsAndTheLockedPairIsHighlighted) {
  EulerConvention c = *parse_euler_convention("XYZ");
  const glm::vec3 center(1.0f, 2.0f, 3.0f);
  const std::array<float, 3> radii{3.0f, 2.0f, 1.0f};
  auto check = [&](const std::vector<WorldSegment>& segments, bool expect_highlight) {
    const glm::vec4 warning{1.0f, 0.85f, 0.1f, 1.0f};
    int highlighted = 0;
    for (const WorldSegment& s : segments) {
      float d = glm::length(s.a - center);
      bool on_a_ring = false;
      for (float r : radii) on_a_ring |= std::abs(d - r) < 1e-4f || (d > 0.9f * r && d < 1.1f * r);
      EXPECT_TRUE(on_a_ring) << d;
      highlighted += s.color == warning;
    }
    if (expect_highlight)
      EXPECT_EQ(highlighted, 2 * (static_cast<int>(segments.size()) / 3));  // rings 0 and 2 only
    else
      EXPECT_EQ(highlighted, 0);
  };
  check(gimbal_ring_segments(gimbal_rings({0.3, 0.5 * kPi, -0.7}, c), center, radii, 0.01), true);
  check(gimbal_ring_segments(gimbal_rings({0.3, 0.2, -0.7}, c), center, radii, 0.01), false);
}

}  // namespace
}  // namespace qv
