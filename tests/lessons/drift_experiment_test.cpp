// Tests of ui/drift_experiment.h: correction keeps both representations on the rotations, and without
// it the float matrix drifts further than the float quaternion (measured: ~1.3e-3 against ~4.7e-4 after
// 1e6 steps, docs/viewer.md). The measures are checked on hand-built inputs.
#include "lessons/drift_experiment.h"

#include <cmath>

#include <gtest/gtest.h>

namespace qv {
namespace {

TEST(DriftMeasures, OrthogonalityErrorOfAStretchIsTwoEpsPlusEpsSquared) {
  // diag(1 + e, 1, 1): M M^T - I = diag(2e + e^2, 0, 0), whose Frobenius norm is 2e + e^2.
  const float e = 1.0f / 1024.0f;  // exact in float
  glm::mat3 m(1.0f);
  m[0][0] = 1.0f + e;
  EXPECT_NEAR(orthogonality_error(m), 2.0 * e + double(e) * e, 1e-15);
  EXPECT_EQ(orthogonality_error(glm::mat3(1.0f)), 0.0);
}

TEST(DriftMeasures, NormErrorIsDistanceOfTheLengthFromOne) {
  EXPECT_EQ(norm_error(glm::quat(2.0f, 0.0f, 0.0f, 0.0f)), 1.0);
  EXPECT_NEAR(norm_error(glm::quat(0.6f, 0.0f, 0.8f, 0.0f)), 0.0, 1e-7);  // 3-4-5
}

TEST(DriftMeasures, ReorthonormalizeGivesARotationKeepingTheFirstColumnsDirection) {
  glm::mat3 m(glm::vec3(2.0f, 0.1f, 0.0f), glm::vec3(0.3f, 1.5f, 0.2f), glm::vec3(0.0f, 0.0f, 7.0f));
  glm::mat3 r = reorthonormalize(m);
  EXPECT_LT(orthogonality_error(r), 1e-6);
  EXPECT_GT(glm::determinant(r), 0.0f);
  EXPECT_NEAR(glm::dot(r[0], glm::normalize(m[0])), 1.0f, 1e-6f);
}

TEST(Drift, CorrectionKeepsBothErrorsAtRoundingLevel) {
  DriftSettings s;
  s.steps = 200000;
  const Expected<DriftSeries> run = run_drift(s);
  ASSERT_TRUE(run.has_value()) << run.error().message;
  const DriftSeries& r = *run;
  for (std::size_t i = 0; i < r.step.size(); ++i) {
    EXPECT_LT(r.matrix_error_corrected[i], 2e-6) << "step " << r.step[i];
    EXPECT_LT(r.quat_error_corrected[i], 5e-7) << "step " << r.step[i];
  }
}

TEST(Drift, WithoutCorrectionTheMatrixDriftsMoreThanTheQuaternion) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    DriftSettings s;
    s.steps = 300000;
    s.seed = seed;
    const Expected<DriftSeries> run = run_drift(s);
    ASSERT_TRUE(run.has_value());
    const DriftSeries& r = *run;
    double m = r.matrix_error.back(), q = r.quat_error.back();
    EXPECT_GT(m, q) << "seed " << seed;
    // Both leave rounding level by orders of magnitude: the accumulation, not one step, is the cause.
    EXPECT_GT(m, 100.0 * r.matrix_error_corrected.back()) << "seed " << seed;
    EXPECT_GT(q, 10.0 * r.quat_error_corrected.back()) << "seed " << seed;
    EXPECT_GT(m, 1e-5);
  }
}

TEST(Drift, SamplesAreSpreadOverTheRunAndEndAtTheLastStep) {
  DriftSettings s;
  s.steps = 1000;
  s.samples = 7;
  const DriftSeries r = run_drift(s).value();
  ASSERT_EQ(r.step.size(), 7u);
  ASSERT_EQ(r.matrix_error.size(), 7u);
  EXPECT_EQ(r.step.back(), 1000);
  for (std::size_t i = 1; i < r.step.size(); ++i) EXPECT_GT(r.step[i], r.step[i - 1]);
}

TEST(Drift, SameSeedSameStreamOtherSeedOtherStream) {
  DriftSettings s;
  s.steps = 5000;
  const DriftSeries a = run_drift(s).value(), b = run_drift(s).value();
  EXPECT_EQ(a.matrix_error, b.matrix_error);
  s.seed = 99;
  EXPECT_NE(run_drift(s).value().matrix_error, a.matrix_error);
}

TEST(Drift, BadSettingsAreRefusedWithASentence) {
  DriftSettings s;
  s.steps = 0;
  const Expected<DriftSeries> r = run_drift(s);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("steps"), std::string::npos);
  EXPECT_EQ(r.error().kind, ErrorKind::bad_input);
  s = {};
  s.max_step_deg = std::nanf("");
  ASSERT_FALSE(validate(s).has_value());
  EXPECT_NE(validate(s).error().message.find("step angle"), std::string::npos);
  s = {};
  s.correct_every = 0;
  EXPECT_FALSE(validate(s).has_value());
  EXPECT_TRUE(validate(DriftSettings{}).has_value());
}

}  // namespace
}  // namespace qv
