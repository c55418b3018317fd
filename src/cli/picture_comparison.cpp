#include "cli/picture_comparison.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "image/png_io.h"
#include "text/printable.h"

namespace qv {
namespace {

// A number in [low, high] covering the whole of `text`, or nullopt.
std::optional<double> number_in(const std::string& text, double low, double high) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(v >= low && v <= high)) return std::nullopt;
  return v;
}

}  // namespace

Expected<CompareTolerance> parse_threshold(const std::string& text, CompareTolerance base) {
  const auto bad = [&](const std::string& why) {
    return fail(ErrorKind::bad_input, "--threshold " + quoted_printable(text) + ": " + why +
                                          " (takes pixel=LEVELS,failing=PERCENT,mean=LEVELS,max=LEVELS)");
  };
  if (text.empty()) return bad("empty");
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    const std::size_t equals = part.find('=');
    if (equals == std::string::npos) return bad(quoted_printable(part) + " is not NAME=VALUE");
    const std::string name = part.substr(0, equals);
    std::string value = part.substr(equals + 1);
    if (name == "pixel") {
      const std::optional<double> v = number_in(value, 0, 255);
      if (!v || *v != std::floor(*v)) return bad("pixel takes a whole number of levels 0 to 255");
      base.pixel_tolerance = static_cast<int>(*v);
    } else if (name == "failing") {
      if (!value.empty() && value.back() == '%') value.pop_back();
      const std::optional<double> v = number_in(value, 0, 100);
      if (!v) return bad("failing takes a percentage of the pixels, 0 to 100");
      base.max_failing_fraction = *v / 100.0;
    } else if (name == "mean" || name == "max") {
      const std::optional<double> v = number_in(value, 0, 255);
      if (!v) return bad(name + " takes levels 0 to 255");
      (name == "mean" ? base.max_mean_diff : base.max_max_diff) = *v;
    } else {
      return bad("unknown metric " + quoted_printable(name));
    }
    start = comma + 1;
  }
  return base;
}

std::string comparison_help() {
  const CompareTolerance d;
  char text[1200];
  std::snprintf(text, sizeof text,
                "The comparison is the one of quatview's own golden-image tests. Each pixel's difference d is\n"
                "the smallest, over the reference's 3x3 neighbourhood of that pixel, of the largest channel\n"
                "difference (RGBA, levels 0-255), so an edge moved by one pixel costs nothing. A pixel fails\n"
                "when d > pixel (default %d). The pictures match when at most failing (default %g%%) of the\n"
                "pixels fail, the mean of d is at most mean (default %g) and its maximum at most max (default\n"
                "%g): a few levels of rounding or a one-pixel edge shift pass; a uniform change of 2 levels,\n"
                "a missing triangle or a wrong patch fail. Pictures of different sizes never match.\n"
                "--threshold sets any of them: --threshold pixel=%d,failing=%g%%,mean=%g,max=%g.\n",
                d.pixel_tolerance, 100.0 * d.max_failing_fraction, d.max_mean_diff, d.max_max_diff, d.pixel_tolerance,
                100.0 * d.max_failing_fraction, d.max_mean_diff, d.max_max_diff);
  return text;
}

Expected<Image> read_reference_png(const std::string& path) {
  Expected<Image> image = read_png(path);
  if (!image) return fail_with_prefix("reference: ", image.error());
  return image;
}

Expected<CompareResult> compare_with_reference(const Image& actual, const Image& reference,
                                               const std::string& reference_path, const CompareTolerance& tolerance) {
  if (actual.width != reference.width || actual.height != reference.height) {
    return fail(ErrorKind::bad_input, "reference " + quoted_printable(reference_path) + " is " +
                                          std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                                          ", the picture " + std::to_string(actual.width) + "x" +
                                          std::to_string(actual.height) + ": different sizes never match");
  }
  return compare_images(actual, reference, tolerance);
}

void write_comparison_json(JsonWriter& json, const CompareResult& r, const CompareTolerance& t, const Image& actual) {
  json.begin_object();
  json.key("match").value(r.pass);
  const double size[2] = {double(actual.width), double(actual.height)};
  json.key("size").numbers(size, 2);
  json.key("failing_pixels").value(r.failing_pixels);
  json.key("failing_fraction").value(r.failing_fraction);
  json.key("mean_diff").value(r.mean_diff);
  json.key("max_diff").value(r.max_diff);
  json.key("thresholds").begin_object();
  json.key("pixel").value(t.pixel_tolerance);
  json.key("failing_fraction").value(t.max_failing_fraction);
  json.key("mean_diff").value(t.max_mean_diff);
  json.key("max_diff").value(t.max_max_diff);
  json.end_object();
  json.end_object();
}

}  // namespace qv
