#include "math/degrees.h"

#include <cmath>

namespace qv {

double reduce_degrees(double deg) {
  if (!std::isfinite(deg)) return deg;
  // fmod is exact; so is the one +-360 below (Sterbenz: the operands are within a factor 2 of each other).
  double r = std::fmod(deg, 360.0);
  if (r > 180.0) r -= 360.0;
  if (r <= -180.0) r += 360.0;
  return r + 0.0;  // -0 becomes 0
}

double degrees_to_radians(double deg) { return reduce_degrees(deg) * (3.141592653589793 / 180.0); }

double reduce_degrees_keeping_sign(double deg) {
  if (!std::isfinite(deg)) return deg;
  double r = std::fmod(deg, 720.0);  // exact, as is the one +-720 (Sterbenz)
  if (r > 360.0) r -= 720.0;
  if (r <= -360.0) r += 720.0;
  return r + 0.0;
}

double degrees_to_radians_keeping_sign(double deg) {
  return reduce_degrees_keeping_sign(deg) * (3.141592653589793 / 180.0);
}

}  // namespace qv
