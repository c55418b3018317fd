// drift_experiment.h: the same stream of small rotations accumulated in float as a 3x3 matrix and as a
// quaternion, measuring how far each leaves the rotations: ||R R^T - I|| (Frobenius) and ||q| - 1|, with
// and without periodic correction (Gram-Schmidt for the matrix, q / |q| with sqrt for the quaternion).
// Measured by this experiment (float): 1e6 increments leave ||q| - 1| ~ 5e-4 unnormalised; matrices drift further.
// The stream is deterministic for a seed (its own generator, not std::uniform_*), so runs compare.
#pragma once

#include "error/error.h"

#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

namespace qv {

struct DriftSettings {
  int steps = 100000;         // rotations applied, 1 .. 10'000'000
  float max_step_deg = 1.0f;  // each rotation turns by an angle uniform in (0, max] about a random axis
  int correct_every = 1;      // the corrected run re-orthonormalises every this many steps (>= 1)
  unsigned seed = 1;
  int samples = 200;  // points recorded over the run, 2 .. 10'000
};

// A bad_input error naming the bad field and its range when the settings are not usable.
Expected<void> validate(const DriftSettings& settings);

struct DriftSeries {
  std::vector<int> step;                       // the step after which each sample was taken (increasing, last == steps)
  std::vector<double> matrix_error;            // ||R R^T - I||_F, never corrected
  std::vector<double> quat_error;              // ||q| - 1|, never corrected
  std::vector<double> matrix_error_corrected;  // measured right after a step, before its correction
  std::vector<double> quat_error_corrected;
};

// validate()'s error for unusable settings.
Expected<DriftSeries> run_drift(const DriftSettings& settings);

// The measures, evaluated in double so that they do not round to 0.
double orthogonality_error(const glm::mat3& m);  // ||m m^T - I||_F
double norm_error(const glm::quat& q);           // ||q| - 1|
// Gram-Schmidt on the columns (x, then y, z = x cross y): the nearest-enough rotation for drift.
glm::mat3 reorthonormalize(const glm::mat3& m);

}  // namespace qv
