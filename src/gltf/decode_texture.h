// decode_texture.h: PNG or JPEG bytes to an RGBA8 TextureImage (stb_image), with the size checked from
// the header before any pixel is decoded, so a 58-byte PNG that claims 100000 x 100000 pixels costs
// nothing. Failures are a sentence for a warning; the caller keeps the mesh. No tinygltf here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/vec2.hpp>

#include "error/error.h"
#include "mesh/mesh_data.h"

namespace qv {

// The width and height the image's header declares, or an error ("not a PNG or JPEG image that decodes").
Expected<glm::ivec2> texture_size(const std::uint8_t* bytes, std::size_t size);

Expected<TextureImage> decode_texture(const std::uint8_t* bytes, std::size_t size, std::uint64_t max_pixels);

}  // namespace qv
