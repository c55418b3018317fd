// picture_comparison.h: a picture against a reference PNG from the command line (`quatview render
// --reference`, `quatview compare`), with the metrics and tolerance of the project's own golden-image tests
// (image/image_compare.h): the share of failing pixels, the mean and the maximum of the 3x3-neighbourhood
// difference, in 8-bit levels. `--threshold` sets them by name; --help shows the defaults from
// CompareTolerance itself, so the text and the comparison cannot disagree.
#pragma once

#include <string>

#include "error/error.h"
#include "image/image.h"
#include "image/image_compare.h"
#include "json/json_writer.h"

namespace qv {

// "pixel=8,failing=0.1%,mean=1,max=64" (any subset, any order; failing in percent, the '%' optional):
// `base` with the named values changed. A bad_input error names the part it does not take.
Expected<CompareTolerance> parse_threshold(const std::string& text, CompareTolerance base = {});

// The --help paragraph: what the metrics are, what the defaults mean, how --threshold names them.
std::string comparison_help();

// The reference picture; a bad_input error ("reference 'r.png': file does not exist") when it is missing,
// unreadable or not a PNG.
Expected<Image> read_reference_png(const std::string& path);

// The comparison, or a bad_input error when the sizes differ (a picture of another size is not a
// "differs": the command that made the reference was another).
Expected<CompareResult> compare_with_reference(const Image& actual, const Image& reference,
                                               const std::string& reference_path, const CompareTolerance& tolerance);

// The measured values and their thresholds as one JSON object at the writer's position:
// {"match", "size": [w, h], "failing_pixels", "failing_fraction", "mean_diff", "max_diff",
//  "thresholds": {"pixel", "failing_fraction", "mean_diff", "max_diff"}}; levels out of 255.
void write_comparison_json(JsonWriter& json, const CompareResult& result, const CompareTolerance& tolerance,
                           const Image& actual);

}  // namespace qv
