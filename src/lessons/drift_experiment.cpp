#include "lessons/drift_experiment.h"

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

namespace qv {
namespace {

// splitmix64: a fixed, portable stream (std::uniform_real_distribution differs between libraries).
struct Stream {
  std::uint64_t state;
  double next_unit() {  // in [0, 1)
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  // Uniform on the unit sphere (Archimedes: z uniform in [-1, 1], azimuth uniform).
  glm::dvec3 next_axis() {
    double z = 2.0 * next_unit() - 1.0;
    double phi = 2.0 * 3.14159265358979323846 * next_unit();
    double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }
};

}  // namespace

Expected<void> validate(const DriftSettings& s) {
  if (s.steps < 1 || s.steps > 10000000) return fail(ErrorKind::bad_input, "steps must be between 1 and 10000000");
  if (!(s.max_step_deg > 0.0f && s.max_step_deg <= 180.0f))
    return fail(ErrorKind::bad_input, "the largest step angle must be in (0, 180] degrees");
  if (s.correct_every < 1) return fail(ErrorKind::bad_input, "correct every must be at least 1 step");
  if (s.samples < 2 || s.samples > 10000) return fail(ErrorKind::bad_input, "samples must be between 2 and 10000");
  return {};
}

double orthogonality_error(const glm::mat3& m) {
  glm::dmat3 d(m);
  glm::dmat3 e = d * glm::transpose(d) - glm::dmat3(1.0);
  double sum = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) sum += e[c][r] * e[c][r];
  return std::sqrt(sum);
}

double norm_error(const glm::quat& q) {
  glm::dquat d(q);
  return std::abs(std::sqrt(d.w * d.w + d.x * d.x + d.y * d.y + d.z * d.z) - 1.0);
}

glm::mat3 reorthonormalize(const glm::mat3& m) {
  glm::vec3 x = glm::normalize(m[0]);
  glm::vec3 y = glm::normalize(m[1] - glm::dot(m[1], x) * x);
  return glm::mat3(x, y, glm::cross(x, y));
}

Expected<DriftSeries> run_drift(const DriftSettings& s) {
  if (Expected<void> usable = validate(s); !usable) return fail(usable.error());
  DriftSeries out;

  Stream stream{s.seed};
  const double max_half_angle = 0.5 * static_cast<double>(s.max_step_deg) * 3.14159265358979323846 / 180.0;
  glm::mat3 m(1.0f), m_fixed(1.0f);
  glm::quat q(1.0f, 0.0f, 0.0f, 0.0f), q_fixed(1.0f, 0.0f, 0.0f, 0.0f);
  int next_sample = 0;
  auto sample_step = [&](int i) {  // the i-th of `samples` points, spread evenly, the last at `steps`
    return static_cast<int>(std::llround(static_cast<double>(s.steps) * (i + 1) / s.samples));
  };
  for (int step = 1; step <= s.steps; ++step) {
    // Each increment is exact in double and rounded once to float, so both representations start every
    // step from the same rotation; only the float accumulation differs.
    glm::dvec3 axis = stream.next_axis();
    double h = max_half_angle * stream.next_unit();
    glm::dquat dq(std::cos(h), std::sin(h) * axis);
    glm::quat inc_q(dq);
    glm::mat3 inc_m(glm::mat3_cast(dq));
    m = inc_m * m;
    q = inc_q * q;
    m_fixed = inc_m * m_fixed;
    q_fixed = inc_q * q_fixed;
    bool record = next_sample < s.samples && step >= sample_step(next_sample);
    if (record) {
      out.step.push_back(step);
      out.matrix_error.push_back(orthogonality_error(m));
      out.quat_error.push_back(norm_error(q));
      out.matrix_error_corrected.push_back(orthogonality_error(m_fixed));
      out.quat_error_corrected.push_back(norm_error(q_fixed));
      while (next_sample < s.samples && step >= sample_step(next_sample)) ++next_sample;
    }
    if (step % s.correct_every == 0) {
      m_fixed = reorthonormalize(m_fixed);
      q_fixed = glm::normalize(q_fixed);  // sqrt-based: q / sqrt(dot(q, q))
    }
  }
  return out;
}

}  // namespace qv
