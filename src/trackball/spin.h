// spin.h: the closed forms of a released trackball's spin, evaluated from the time since release, never by
// stepping frames: the same instant gives the same angle at 30, 60 or 144 Hz. Damping is a half-life h in
// seconds (speed halves every h): omega(t) = omega0 * 2^(-t/h), so the angle turned by time t is
// omega0 * h / ln 2 * (1 - 2^(-t/h)) and the whole coast is omega0 * h / ln 2. h = 0 means no damping:
// constant speed, angle omega0 * t. (Per-frame factors, as in three.js TrackballControls, coast 0.45 s at
// 60 Hz but 0.19 s at 144 Hz.) Angles in radians, speeds in radians per second, times in seconds.
#pragma once

namespace qv {

// Below this speed a damped spin is over, whatever the ball's size.
constexpr double kSpinStopRadS = 1e-4;

// A spin whose ball rim moves slower than this is over (or, at release, never starts): under a pixel a
// frame at 60 Hz, motion nobody sees but which keeps the picture in its reduced moving quality.
constexpr double kSpinEndRimPxS = 60.0;

// The speed below which a spin on a ball of rim_radius_px (window units) is over: kSpinEndRimPxS over
// the radius, never below kSpinStopRadS (kSpinStopRadS for a zero or non-finite radius).
double spin_end_speed_rad_s(double rim_radius_px);

// Speed at time t_s >= 0 after release.
double spin_speed_rad_s(double omega0_rad_s, double half_life_s, double t_s);

// Angle turned between release and t_s >= 0 (negative t_s counts as 0).
double spin_angle_rad(double omega0_rad_s, double half_life_s, double t_s);

// The time after release at which a damped spin falls below stop_rad_s (> 0); infinity when undamped
// (half_life_s == 0) with a faster speed, 0 when the spin starts at or below the stop speed.
double spin_stop_time_s(double omega0_rad_s, double half_life_s, double stop_rad_s = kSpinStopRadS);

// The whole angle a damped spin turns, omega0 * h / ln 2 (infinity when undamped and moving).
double spin_total_angle_rad(double omega0_rad_s, double half_life_s);

}  // namespace qv
