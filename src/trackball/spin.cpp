#include "trackball/spin.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qv {

double spin_speed_rad_s(double omega0_rad_s, double half_life_s, double t_s) {
  if (t_s <= 0.0 || half_life_s <= 0.0) return omega0_rad_s;
  return omega0_rad_s * std::exp2(-t_s / half_life_s);
}

double spin_angle_rad(double omega0_rad_s, double half_life_s, double t_s) {
  if (t_s <= 0.0) return 0.0;
  if (half_life_s <= 0.0) return omega0_rad_s * t_s;
  // -expm1(-x) = 1 - e^-x without cancellation at small t.
  return omega0_rad_s * half_life_s / std::log(2.0) * -std::expm1(-t_s / half_life_s * std::log(2.0));
}

double spin_end_speed_rad_s(double rim_radius_px) {
  if (!(rim_radius_px > 0.0) || !std::isfinite(rim_radius_px)) return kSpinStopRadS;
  return std::max(kSpinStopRadS, kSpinEndRimPxS / rim_radius_px);
}

double spin_stop_time_s(double omega0_rad_s, double half_life_s, double stop_rad_s) {
  const double speed = std::fabs(omega0_rad_s);
  if (speed <= stop_rad_s) return 0.0;
  if (half_life_s <= 0.0) return std::numeric_limits<double>::infinity();
  return half_life_s * std::log2(speed / stop_rad_s);
}

double spin_total_angle_rad(double omega0_rad_s, double half_life_s) {
  if (half_life_s <= 0.0) {
    return omega0_rad_s == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), omega0_rad_s);
  }
  return omega0_rad_s * half_life_s / std::log(2.0);
}

}  // namespace qv
