// random_rotations.h: reproducible test inputs. Uniformly distributed unit quaternions by Shoemake's
// subgroup algorithm (Graphics Gems III, "Uniform random rotations"), from a fixed seed.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include <glm/gtc/quaternion.hpp>

namespace qv::test {

inline std::vector<glm::dquat> random_rotations(int count, unsigned seed = 12345) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double two_pi = 6.283185307179586;
  std::vector<glm::dquat> out;
  for (int i = 0; i < count; ++i) {
    double u1 = uniform(rng), u2 = uniform(rng), u3 = uniform(rng);
    double r1 = std::sqrt(1.0 - u1), r2 = std::sqrt(u1);
    out.emplace_back(r2 * std::cos(two_pi * u3), r1 * std::sin(two_pi * u2), r1 * std::cos(two_pi * u2),
                     r2 * std::sin(two_pi * u3));
  }
  return out;
}

inline std::vector<double> random_uniform(int count, double lo, double hi, unsigned seed = 777) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(lo, hi);
  std::vector<double> out;
  for (int i = 0; i < count; ++i) out.push_back(uniform(rng));
  return out;
}

// max |a_ij - b_ij| for GLM matrices of any size.
template <typename M>
double max_abs_diff(const M& a, const M& b) {
  double out = 0.0;
  for (int c = 0; c < a.length(); ++c) {
    for (int r = 0; r < a[c].length(); ++r) out = std::fmax(out, std::fabs(double(a[c][r]) - double(b[c][r])));
  }
  return out;
}

}  // namespace qv::test
