// Textures against the model's budget: an image is decoded once however many textures use it (40
// textures of one image were 40 decodes, ~10 GiB for one 8192² PNG), and the decoded pixels of all
// textures together stay within LoadOptions::max_model_texture_pixels; the textures past it are named
// in a warning and drawn without, as other textures that cannot be used are.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gltf/load_model.h"
#include "gltf_builder.h"

namespace qv {
namespace {

using test::temp_folder;

// A textured triangle and `count` materials, material i with texture i as its base colour; texture i
// samples image source(i) with sampler sampler(i) (-1: none). Each image is the 1x1 PNG.
template <typename Source, typename Sampler>
Expected<LoadedModel> load_textures(const std::string& name, int count, int images, Source source, Sampler sampler,
                                    const LoadOptions& options = {}) {
  std::string image_list, textures, materials;
  for (int i = 0; i < images; ++i) image_list += std::string(i ? "," : "") + "{\"uri\":\"" + test::kWhitePngUri + "\"}";
  for (int i = 0; i < count; ++i) {
    textures += std::string(i ? "," : "") + "{\"source\":" + std::to_string(source(i)) +
                (sampler(i) >= 0 ? ",\"sampler\":" + std::to_string(sampler(i)) : "") + "}";
    materials += std::string(i ? "," : "") +
                 "{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":" + std::to_string(i) + "}}}";
  }
  const std::string path = temp_folder(name) + "/model.gltf";
  test::write_textured_triangle(path, "\"samplers\":[{\"wrapS\":10497},{\"wrapS\":33071}],\"images\":[" + image_list +
                                          "],\"textures\":[" + textures + "],\"materials\":[" + materials + "]");
  return load_model(path, options);
}

int count_containing(const std::vector<std::string>& warnings, const std::string& part) {
  int n = 0;
  for (const std::string& warning : warnings) n += warning.find(part) != std::string::npos;
  return n;
}

TEST(TextureBudget, TexturesSharingAnImageAndItsSamplingShareOneDecode) {
  const Expected<LoadedModel> r = load_textures(
      "shared", 40, 1, [](int) { return 0; }, [](int) { return -1; });
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_EQ(r->mesh.textures.size(), 1u);
  ASSERT_EQ(r->mesh.materials.size(), 40u);
  for (const Material& material : r->mesh.materials) EXPECT_EQ(material.base_color_texture, 0);
  EXPECT_TRUE(r->warnings.empty());
}

TEST(TextureBudget, ASecondSamplingOfAnImageIsItsOwnTextureWithTheSamePixels) {
  const Expected<LoadedModel> r = load_textures(
      "sampled", 40, 1, [](int) { return 0; }, [](int i) { return i % 2; });
  ASSERT_TRUE(r.has_value()) << r.error().message;
  ASSERT_EQ(r->mesh.textures.size(), 2u);
  EXPECT_EQ(r->mesh.textures[0].wrap_s, 10497);  // REPEAT
  EXPECT_EQ(r->mesh.textures[1].wrap_s, 33071);  // CLAMP_TO_EDGE
  EXPECT_EQ(r->mesh.textures[0].rgba, r->mesh.textures[1].rgba);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(r->mesh.materials[size_t(i)].base_color_texture, i % 2) << i;
}

TEST(TextureBudget, TexturesPastTheModelsBudgetAreNamedAndDrawnUntextured) {
  LoadOptions options;
  options.max_model_texture_pixels = 3;  // three of the 1x1 images
  const Expected<LoadedModel> r = load_textures(
      "budget", 5, 5, [](int i) { return i; }, [](int) { return -1; }, options);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->mesh.textures.size(), 3u);
  EXPECT_EQ(r->summary.decoded_texture_count, 3);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(r->mesh.materials[size_t(i)].base_color_texture, i < 3 ? i : -1) << i;
  EXPECT_EQ(count_containing(r->warnings,
                             "materials[3].pbrMetallicRoughness.baseColorTexture: textures[3] "
                             "(images[3], 1 x 1 pixels) would pass the model's texture budget of 3 "
                             "pixels (3 decoded already); drawn untextured"),
            1);
  EXPECT_EQ(count_containing(r->warnings, "textures[4] (images[4], 1 x 1 pixels) would pass"), 1);
  EXPECT_EQ(r->warnings.size(), 2u);
}

TEST(TextureBudget, EachSamplingOfAnImageCountsAgainstTheBudget) {
  LoadOptions options;
  options.max_model_texture_pixels = 1;
  const Expected<LoadedModel> r = load_textures(
      "copies", 4, 1, [](int) { return 0; }, [](int i) { return i % 2; }, options);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->mesh.textures.size(), 1u);
  // Textures 1 and 3 sample with the other sampler: both named, the image was decoded once.
  EXPECT_EQ(count_containing(r->warnings, "textures[1] (images[0], 1 x 1 pixels) would pass"), 1);
  EXPECT_EQ(count_containing(r->warnings, "textures[3] (images[0], 1 x 1 pixels) would pass"), 1);
  EXPECT_EQ(r->warnings.size(), 2u);
}

}  // namespace
}  // namespace qv
