// trackball_lab_pictures.h: the trackball lab's pictures. Per variant, side by side: the heat map of the
// angle per pixel over the ball's disk (dark blue 0, through green, to yellow at the scale's top and
// beyond; grey outside the silhouette) and the model after the path; and all of them in one overview.
#pragma once

#include <string>
#include <vector>

#include "error/error.h"
#include "image/image.h"
#include "lab/trackball_lab.h"

namespace qv {

// The heat map scale's top: four times the plain sphere's angle per pixel at the ball's centre (1 / R
// radians for a ball of R pixels), so the doubled rules sit mid-scale and the sphere's rim saturates.
double heat_map_top_deg_per_px(const LabResult& result);

// The heat map, size x size pixels over the ball's bounding square.
Image heat_map_image(const TrackballSettings& settings, glm::vec2 window, int size, double top_deg_per_px);

// The file each variant's picture gets in the --out folder: its name with '-' for spaces, ".png".
std::string lab_picture_file(const LabVariant& variant);

// Writes every variant's picture and overview.png into the folder `out_dir` (atomically, all or none):
// the model at `model_path` rendered headless after each variant's path, size x size pixels.
// Errors: bad_input (the model), no_display (no OpenGL), cannot_write.
Expected<std::vector<std::string>> write_lab_pictures(const LabResult& result, const std::string& out_dir,
                                                      const std::string& model_path, int size);

}  // namespace qv
