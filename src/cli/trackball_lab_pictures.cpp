#include "cli/trackball_lab_pictures.h"

#include <algorithm>
#include <cmath>

#include "fileio/atomic_file_set.h"
#include "hosts/headless_render.h"
#include "image/png_io.h"

namespace qv {
namespace {

constexpr double kDegPerRad = 57.295779513082320876798154814105;
constexpr int kGapPx = 4;
constexpr int kOverviewColumns = 3;
const Rgba8 kOutside{48, 48, 48, 255};

// Five stops of matplotlib's viridis (perceptually uniform, readable in grey and by most colour-blind eyes).
Rgba8 viridis(double s) {
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  s = std::clamp(s, 0.0, 1.0) * 4.0;
  const int i = std::min(3, int(s));
  const double f = s - i;
  auto mix = [&](int c) { return std::uint8_t(std::lround(stops[i][c] + f * (stops[i + 1][c] - stops[i][c]))); };
  return {mix(0), mix(1), mix(2), 255};
}

void blit(Image& to, const Image& from, int x0, int y0) {
  for (int y = 0; y < from.height && y0 + y < to.height; ++y)
    for (int x = 0; x < from.width && x0 + x < to.width; ++x) to.set_pixel(x0 + x, y0 + y, from.pixel(x, y));
}

}  // namespace

double heat_map_top_deg_per_px(const LabResult& result) {
  const float unit_px = 0.5f * std::min(result.path.window.x, result.path.window.y);
  return 4.0 * kDegPerRad / double(result.radius_fraction * unit_px);
}

Image heat_map_image(const TrackballSettings& settings, glm::vec2 window, int size, double top_deg_per_px) {
  const std::vector<double> grid = angle_per_pixel_grid(settings, window, size);
  Image image = make_image(size, size, kOutside);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double v = grid[std::size_t(y * size + x)];
      if (std::isfinite(v)) image.set_pixel(x, y, viridis(v / top_deg_per_px));
    }
  }
  return image;
}

std::string lab_picture_file(const LabVariant& variant) {
  std::string name = variant.name;
  std::replace(name.begin(), name.end(), ' ', '-');
  return name + ".png";
}

Expected<std::vector<std::string>> write_lab_pictures(const LabResult& result, const std::string& out_dir,
                                                      const std::string& model_path, int size) {
  const double top = heat_map_top_deg_per_px(result);
  const int pair_width = 2 * size + kGapPx;
  const int count = int(result.variants.size());
  const int rows = (count + kOverviewColumns - 1) / kOverviewColumns;
  Image overview = make_image(kOverviewColumns * (pair_width + kGapPx) - kGapPx, rows * (size + kGapPx) - kGapPx,
                              Rgba8{0, 0, 0, 255});
  AtomicFileSet files;
  std::vector<std::string> written;
  for (int i = 0; i < count; ++i) {
    const LabMeasures& m = result.variants[std::size_t(i)];
    HeadlessOptions options;
    options.size = {size, size};
    options.size_given = true;
    options.orientation = glm::dquat(m.end);
    Expected<HeadlessPicture> model = render_headless(model_path, options);
    if (!model) return fail(model.error());
    Image pair = make_image(pair_width, size, Rgba8{0, 0, 0, 255});
    blit(pair, heat_map_image(m.variant.settings, result.path.window, size, top), 0, 0);
    blit(pair, model->image, size + kGapPx, 0);
    blit(overview, pair, (i % kOverviewColumns) * (pair_width + kGapPx), (i / kOverviewColumns) * (size + kGapPx));
    const std::string path = out_dir + "/" + lab_picture_file(m.variant);
    Expected<std::string> png = png_bytes(pair);
    if (!png) return fail(png.error());
    if (Expected<void> added = files.add(path, *png, "PNG"); !added) return fail(added.error());
    written.push_back(path);
  }
  Expected<std::string> png = png_bytes(overview);
  if (!png) return fail(png.error());
  const std::string overview_path = out_dir + "/overview.png";
  if (Expected<void> added = files.add(overview_path, *png, "PNG"); !added) return fail(added.error());
  written.push_back(overview_path);
  if (Expected<void> committed = files.commit(); !committed) return fail(committed.error());
  return written;
}

}  // namespace qv
