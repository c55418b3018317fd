// png_io.h: PNG files to and from Image (RGBA8, rows top to bottom). Reading accepts any PNG that stb_image
// decodes (grey, palette, 16-bit, with or without alpha) and converts it to RGBA8; anything else gives a
// one-line error sentence naming the file: missing file, not a PNG, truncated or corrupt, too large (more
// than the render cap, render_size.h, per side).
// Writing always stores 8-bit RGBA, so write_png then read_png gives back the same bytes.
#pragma once

#include <string>

#include "error/error.h"
#include "image/image.h"

namespace qv {

// Writes `image` as an 8-bit RGBA PNG. A cannot_write error if the image is invalid (see is_valid) or the
// file cannot be written (missing folder, no permission, disk full). The folder is not created.
Expected<void> write_png(const std::string& path, const Image& image);

// The bytes write_png would write, for a caller that commits several files together
// (fileio/atomic_file_set.h) or under a new name (fileio/new_file.h). A cannot_write error (without a
// path) for an invalid image.
Expected<std::string> png_bytes(const Image& image);

// Reads a PNG as RGBA8, or a bad_input error.
Expected<Image> read_png(const std::string& path);

}  // namespace qv
