// image_compare.h: screenshot comparison that survives Mesa updates (rasterisation rules and rounding
// move edges by a pixel and colours by a few levels) but still catches a missing triangle.
//
// All differences are in 8-bit levels (0..255), so the literature's "8/255" is 8 here. For each pixel p
// of `actual`:
//   d(p) = min over q in the golden's 3x3 neighbourhood of p (clipped at the border)
//          of max over r, g, b, a of |actual(p) - golden(q)|.
// Because the neighbourhood contains p itself, d(p) > pixel_tolerance means exactly "the pixel differs by
// more than the tolerance and no golden neighbour matches it either": that pixel fails.
// The mean and the maximum are taken over d as well, not over the plain difference. That is our
// choice of a robust maximum: an edge shifted by one pixel gives d = 0 along the edge (so neither mean
// nor maximum sees it), while a missing or wrong patch at least 3 px wide keeps its full difference in d.
// The comparison passes when failing_fraction <= max_failing_fraction, mean_diff <= max_mean_diff and
// max_diff <= max_max_diff. Images of different sizes never pass.
#pragma once

#include <string>

#include "image/image.h"

namespace qv {

struct CompareTolerance {
  int pixel_tolerance = 8;              // levels; a pixel with d above this fails
  double max_failing_fraction = 0.001;  // of all pixels (0.1 %)
  double max_mean_diff = 1.0;           // levels, mean of d over all pixels
  double max_max_diff = 64.0;           // levels, largest d
};

struct CompareResult {
  bool pass = false;
  double failing_fraction = 0.0;  // failing pixels / all pixels
  double mean_diff = 0.0;         // levels
  double max_diff = 0.0;          // levels
  int failing_pixels = 0;
  std::string summary;  // one line: verdict, each metric against its threshold, sizes
  // Same size as the images when they match in size, else empty: the golden as dimmed grey, failing
  // pixels bright red, pixels that differ but within tolerance dark orange.
  Image diff;
};

CompareResult compare_images(const Image& actual, const Image& golden, const CompareTolerance& tolerance = {});

}  // namespace qv
