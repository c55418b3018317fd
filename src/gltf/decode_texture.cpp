#include "gltf/decode_texture.h"

#include <climits>

#include <stb_image.h>

namespace qv {

Expected<glm::ivec2> texture_size(const std::uint8_t* bytes, std::size_t size) {
  if (!bytes || size == 0) {
    return fail(ErrorKind::bad_input, "no image data");
  }
  if (size > std::size_t(INT_MAX)) {
    return fail(ErrorKind::bad_input, "the image is over 2 GiB");
  }
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, int(size), &width, &height, &channels)) {
    return fail(ErrorKind::bad_input, "not a PNG or JPEG image that decodes");
  }
  return glm::ivec2(width, height);
}

Expected<TextureImage> decode_texture(const std::uint8_t* bytes, std::size_t size, std::uint64_t max_pixels) {
  const Expected<glm::ivec2> declared = texture_size(bytes, size);
  if (!declared) return fail(declared.error());
  int width = declared->x, height = declared->y, channels = 0;
  const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
  if (width <= 0 || height <= 0 || pixels > max_pixels) {
    return fail(ErrorKind::bad_input, "the image is " + std::to_string(width) + " x " + std::to_string(height) +
                                          " pixels, over the cap of " + std::to_string(max_pixels));
  }
  stbi_uc* pixels_rgba = stbi_load_from_memory(bytes, int(size), &width, &height, &channels, 4);
  if (!pixels_rgba) {
    return fail(ErrorKind::bad_input, std::string("the image does not decode (") + stbi_failure_reason() + ")");
  }
  TextureImage image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels_rgba, pixels_rgba + std::size_t(width) * std::size_t(height) * 4);
  stbi_image_free(pixels_rgba);
  return image;
}

}  // namespace qv
