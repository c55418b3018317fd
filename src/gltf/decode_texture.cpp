#include "gltf/decode_texture.h"

#include <climits>

#include <stb_image.h>

namespace qv {

bool decode_texture(const std::uint8_t* bytes, std::size_t size, std::uint64_t max_pixels, TextureImage* image,
                    std::string* error) {
  if (!bytes || size == 0) {
    *error = "no image data";
    return false;
  }
  if (size > std::size_t(INT_MAX)) {
    *error = "the image is over 2 GiB";
    return false;
  }
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, int(size), &width, &height, &channels)) {
    *error = "not a PNG or JPEG image that decodes";
    return false;
  }
  const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
  if (width <= 0 || height <= 0 || pixels > max_pixels) {
    *error = "the image is " + std::to_string(width) + " x " + std::to_string(height) +
             " pixels, over the cap of " + std::to_string(max_pixels);
    return false;
  }
  stbi_uc* pixels_rgba = stbi_load_from_memory(bytes, int(size), &width, &height, &channels, 4);
  if (!pixels_rgba) {
    *error = std::string("the image does not decode (") + stbi_failure_reason() + ")";
    return false;
  }
  image->width = width;
  image->height = height;
  image->rgba.assign(pixels_rgba, pixels_rgba + std::size_t(width) * std::size_t(height) * 4);
  stbi_image_free(pixels_rgba);
  return true;
}

}  // namespace qv
