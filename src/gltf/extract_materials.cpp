#include "gltf/extract_materials.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "gltf/decode_texture.h"
#include "gltf/extension_value.h"
#include "gltf/message_number.h"
#include "gltf/texture_transform.h"
#include "gltf/validate_model.h"

namespace qv {
namespace {

// "drawn untextured" when the base colour is lost, "drawn without it" for the other maps.
std::string consequence(const std::string& where) {
  return where.find("baseColorTexture") != std::string::npos ? "drawn untextured" : "drawn without it";
}

float finite_or(double value, float fallback) {
  return std::isfinite(value) && std::isfinite(float(value)) ? float(value) : fallback;
}

class MaterialReader {
 public:
  MaterialReader(const tinygltf::Model& model, const LoadOptions& options, MeshData* mesh,
                 std::vector<std::string>* warnings)
      : model_(model), options_(options), mesh_(mesh), warnings_(warnings) {}

  Material read(size_t m) {
    const tinygltf::Material& source = model_.materials[m];
    const std::string where = "materials[" + str(m) + "]";
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
    Material material;
    material.name = source.name;
    material.double_sided = source.doubleSided;
    const auto& factor = pbr.baseColorFactor;  // 4 finite numbers (validated)
    material.base_color_factor = glm::vec4(float(factor[0]), float(factor[1]), float(factor[2]), float(factor[3]));
    material.metallic_factor = std::clamp(finite_or(pbr.metallicFactor, 1.0f), 0.0f, 1.0f);
    material.roughness_factor = std::clamp(finite_or(pbr.roughnessFactor, 1.0f), 0.0f, 1.0f);
    if (source.emissiveFactor.size() == 3) {
      for (int c = 0; c < 3; ++c)
        material.emissive_factor[c] = std::max(finite_or(source.emissiveFactor[size_t(c)], 0.0f), 0.0f);
    }
    if (const tinygltf::Value* strength = find_extension(source.extensions, "KHR_materials_emissive_strength")) {
      if (strength->Has("emissiveStrength") && strength->Get("emissiveStrength").IsNumber()) {
        material.emissive_factor *=
            std::max(finite_or(strength->Get("emissiveStrength").GetNumberAsDouble(), 1.0f), 0.0f);
      }
    }
    material.unlit = find_extension(source.extensions, "KHR_materials_unlit") != nullptr;
    if (source.alphaMode == "MASK") material.alpha_mode = AlphaMode::mask;
    if (source.alphaMode == "BLEND") material.alpha_mode = AlphaMode::blend;
    material.alpha_cutoff = std::max(finite_or(source.alphaCutoff, 0.5f), 0.0f);

    const TextureRef base = texture(pbr.baseColorTexture, where + ".pbrMetallicRoughness.baseColorTexture");
    material.base_color_texture = base.texture;
    material.base_color_transform = base.transform;
    material.metallic_roughness =
        texture(pbr.metallicRoughnessTexture, where + ".pbrMetallicRoughness.metallicRoughnessTexture");
    material.normal = texture(source.normalTexture, where + ".normalTexture");
    material.normal_scale = finite_or(source.normalTexture.scale, 1.0f);
    material.occlusion = texture(source.occlusionTexture, where + ".occlusionTexture");
    material.occlusion_strength = std::clamp(finite_or(source.occlusionTexture.strength, 1.0f), 0.0f, 1.0f);
    material.emissive = texture(source.emissiveTexture, where + ".emissiveTexture");
    return material;
  }

 private:
  // TextureInfo, NormalTextureInfo and OcclusionTextureInfo share index, texCoord and extensions.
  template <typename Info>
  TextureRef texture(const Info& info, const std::string& where) {
    TextureRef ref;
    if (info.index < 0 || !options_.load_textures) return ref;
    int tex_coord = info.texCoord;
    if (const tinygltf::Value* ext = find_extension(info.extensions, "KHR_texture_transform")) {
      TextureTransform transform;
      bool ok = true;
      auto pair = [&](const char* key, glm::dvec2* out) {
        if (!ext->Has(key)) return;
        const tinygltf::Value& v = ext->Get(key);
        if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber()) {
          ok = false;
          return;
        }
        *out = {v.Get(0).GetNumberAsDouble(), v.Get(1).GetNumberAsDouble()};
      };
      pair("offset", &transform.offset);
      pair("scale", &transform.scale);
      if (ext->Has("rotation")) {
        ok = ok && ext->Get("rotation").IsNumber();
        if (ok) transform.rotation = ext->Get("rotation").GetNumberAsDouble();
      }
      if (ext->Has("texCoord")) {
        std::uint64_t value = 0;
        ok = ok && extension_count(*ext, "texCoord", 0, &value) && value < 8;
        tex_coord = int(value);
      }
      if (!ok || !texture_transform_matrix(transform, &ref.transform)) {
        warnings_->push_back(where + ".extensions.KHR_texture_transform is not finite numbers; " + consequence(where));
        return {};
      }
    }
    if (tex_coord != 0) {
      warnings_->push_back(where + " uses TEXCOORD_" + std::to_string(tex_coord) + "; only TEXCOORD_0 is read, " +
                           consequence(where));
      return {};
    }
    ref.texture = decoded(info.index, where);
    if (ref.texture < 0) return {};
    return ref;
  }

  // MeshData's texture for a glTF texture, -1 (warned) when it cannot be had. Textures that share an
  // image and its sampling share one MeshData texture; an image is decoded once, and a second sampling
  // of it copies those pixels. Every MeshData texture counts against the model's pixel budget.
  int decoded(int index, const std::string& where) {
    if (auto found = by_texture_.find(index); found != by_texture_.end()) return found->second;
    int& slot = by_texture_[index];
    slot = -1;
    std::string why;
    if (size_t(index) >= model_.textures.size()) {
      why = "texture " + std::to_string(index) + " does not exist (" + str(model_.textures.size()) + " textures)";
    } else {
      const tinygltf::Texture& texture = model_.textures[size_t(index)];
      if (texture.source < 0 || size_t(texture.source) >= model_.images.size()) {
        why = "textures[" + std::to_string(index) + "].source: image " + std::to_string(texture.source) +
              " does not exist (" + str(model_.images.size()) + " images)";
      } else {
        TextureImage sampling;
        if (texture.sampler >= 0) sample(texture, index, &sampling);
        const Sampled key{texture.source, sampling.wrap_s, sampling.wrap_t, sampling.mag_filter, sampling.min_filter};
        if (auto same = by_sampled_image_.find(key); same != by_sampled_image_.end()) return slot = same->second;
        Expected<TextureImage> image = pixels_of(texture.source, index);
        if (!image) {
          why = image.error().message;
        } else {
          image->wrap_s = sampling.wrap_s;
          image->wrap_t = sampling.wrap_t;
          image->mag_filter = sampling.mag_filter;
          image->min_filter = sampling.min_filter;
          slot = by_sampled_image_[key] = int(mesh_->textures.size());
          mesh_->textures.push_back(std::move(*image));
          return slot;
        }
      }
    }
    warnings_->push_back(where + ": " + why + "; " + consequence(where));
    return -1;
  }

  // The pixels of image `source` for texture `index`: decoded the first time, copied from MeshData after;
  // an error sentence (naming the image) when it does not decode or would pass the budget. A failure to
  // decode is remembered; a refusal by the budget is not, so each texture it refuses is named.
  Expected<TextureImage> pixels_of(int source, int index) {
    const std::string name = "images[" + std::to_string(source) + "]";
    if (auto failed = failures_.find(source); failed != failures_.end())
      return fail(ErrorKind::bad_input, failed->second);
    if (auto first = first_decode_.find(source); first != first_decode_.end()) {
      const TextureImage& decoded = mesh_->textures[size_t(first->second)];
      if (Expected<void> fits = charge(decoded.width, decoded.height, name, index); !fits) return fail(fits.error());
      return decoded;
    }
    const auto failed = [&](const Error& error) {
      failures_[source] = name + ": " + error.message;
      return fail(ErrorKind::bad_input, failures_[source]);
    };
    const tinygltf::Image& image = model_.images[size_t(source)];
    const std::uint8_t* bytes = image.image.data();
    size_t size = image.image.size();
    if (image.bufferView >= 0) bytes = buffer_view_bytes(model_, image.bufferView, &size);
    if (!bytes || size == 0) return failed(Error{ErrorKind::bad_input, "could not be read"});
    // The budget from the header, before a pixel is decoded (an image over the per-texture cap is refused
    // as that below).
    const Expected<glm::ivec2> declared = texture_size(bytes, size);
    if (!declared) return failed(declared.error());
    const std::uint64_t pixels = std::uint64_t(declared->x) * std::uint64_t(declared->y);
    if (pixels <= options_.max_texture_pixels) {
      if (Expected<void> fits = charge(declared->x, declared->y, name, index); !fits) return fail(fits.error());
    }
    Expected<TextureImage> decoded = decode_texture(bytes, size, options_.max_texture_pixels);
    if (!decoded) {
      if (pixels <= options_.max_texture_pixels) pixels_used_ -= pixels;  // nothing is held
      return failed(decoded.error());
    }
    first_decode_[source] = int(mesh_->textures.size());  // where the caller puts it next
    return decoded;
  }

  // Takes width x height pixels from the model's budget, or says why not.
  Expected<void> charge(int width, int height, const std::string& name, int index) {
    const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
    const std::uint64_t budget = options_.max_model_texture_pixels;
    if (pixels > budget || pixels_used_ > budget - pixels) {
      return fail(ErrorKind::bad_input, "textures[" + std::to_string(index) + "] (" + name + ", " +
                                            std::to_string(width) + " x " + std::to_string(height) +
                                            " pixels) would pass the model's texture budget of " + str(budget) +
                                            " pixels (" + str(pixels_used_) + " decoded already)");
    }
    pixels_used_ += pixels;
    return {};
  }

  void sample(const tinygltf::Texture& texture, int index, TextureImage* image) {
    if (size_t(texture.sampler) >= model_.samplers.size()) {
      warnings_->push_back("textures[" + std::to_string(index) + "].sampler " + std::to_string(texture.sampler) +
                           " does not exist; default sampling");
      return;
    }
    const tinygltf::Sampler& sampler = model_.samplers[size_t(texture.sampler)];
    auto wrap_ok = [](int w) { return w == 10497 || w == 33071 || w == 33648; };
    auto mag_ok = [](int f) { return f == 9728 || f == 9729; };
    auto min_ok = [](int f) { return f == 9728 || f == 9729 || (f >= 9984 && f <= 9987); };
    if (wrap_ok(sampler.wrapS)) image->wrap_s = sampler.wrapS;
    if (wrap_ok(sampler.wrapT)) image->wrap_t = sampler.wrapT;
    if (mag_ok(sampler.magFilter)) image->mag_filter = sampler.magFilter;
    if (min_ok(sampler.minFilter)) image->min_filter = sampler.minFilter;
  }

  const tinygltf::Model& model_;
  const LoadOptions& options_;
  MeshData* mesh_;
  std::vector<std::string>* warnings_;
  // An image as a texture samples it: MeshData textures are told apart by these.
  using Sampled = std::tuple<int, int, int, int, int>;  // image, wrap s, wrap t, mag filter, min filter
  std::map<int, int> by_texture_;                       // glTF texture -> MeshData texture, or -1 when it failed
  std::map<Sampled, int> by_sampled_image_;             // -> MeshData texture
  std::map<int, int> first_decode_;                     // glTF image -> its first MeshData texture
  std::map<int, std::string> failures_;                 // glTF image -> why it does not decode
  std::uint64_t pixels_used_ = 0;                       // by MeshData::textures, against the budget
};

}  // namespace

void extract_materials(const tinygltf::Model& model, const LoadOptions& options, MeshData* mesh,
                       std::vector<std::string>* warnings) {
  MaterialReader reader(model, options, mesh, warnings);
  for (size_t m = 0; m < model.materials.size(); ++m) mesh->materials.push_back(reader.read(m));
}

}  // namespace qv
