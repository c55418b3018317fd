// degrees.h: angles typed in degrees, reduced exactly before they become radians. fmod is exact in
// binary floating point, so 1e20 degrees reduces to exactly 280 (1e20 mod 360), where multiplying by
// pi/180 first would carry 1e20's rounding into the angle (162.18 degrees instead). Only then is the
// one rounding of the conversion to radians made, on a number in (-180, 180].
#pragma once

namespace qv {

// deg reduced into (-180, 180] exactly (fmod, then one exact add or subtract of 360); non-finite stays so.
double reduce_degrees(double deg);

// reduce_degrees(deg) in radians: the same rotation angle, one rounding.
double degrees_to_radians(double deg);

// deg reduced exactly into (-360, 360]: the same rotation and, unlike reduce_degrees, the same quaternion
// (the half angle keeps its sign), so an angle lerped through 180 does not jump from q to -q.
double reduce_degrees_keeping_sign(double deg);

// reduce_degrees_keeping_sign(deg) in radians, one rounding.
double degrees_to_radians_keeping_sign(double deg);

}  // namespace qv
