// Materials as the loader hands them to the renderer: metallic-roughness factors, alpha modes,
// KHR_materials_emissive_strength, KHR_materials_unlit, KHR_texture_transform (its matrix worked out by
// hand from the extension's definition), and a transform that is not finite costing only its texture.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gltf/load_model.h"
#include "gltf/texture_transform.h"
#include "gltf_builder.h"

namespace qv {
namespace {

std::string error_text(const Expected<LoadedModel>& result) { return result ? "loaded" : result.error().message; }

using test::temp_folder;

// A triangle drawn with material 0 of `materials` (JSON), with a 1x1 PNG as texture 0.
Expected<LoadedModel> load_with_materials(const std::string& name, const std::string& materials) {
  const std::string path = temp_folder(name) + "/model.gltf";
  test::write_textured_triangle(path, std::string("\"images\":[{\"uri\":\"") + test::kWhitePngUri +
                                          "\"}],\"textures\":[{\"source\":0}],\"materials\":" + materials);
  return load_model(path);
}

TEST(Materials, FactorsAlphaEmissiveStrengthAndUnlit) {
  const Expected<LoadedModel> r = load_with_materials(
      "factors",
      "[{\"pbrMetallicRoughness\":{\"metallicFactor\":0.25,\"roughnessFactor\":0.75},\"emissiveFactor\":[1,0.5,0],"
      "\"extensions\":{\"KHR_materials_emissive_strength\":{\"emissiveStrength\":4}},\"alphaMode\":\"MASK\","
      "\"alphaCutoff\":0.3,\"doubleSided\":true},"
      "{\"alphaMode\":\"BLEND\",\"extensions\":{\"KHR_materials_unlit\":{}}},{}]");
  ASSERT_TRUE(r.has_value()) << error_text(r);
  ASSERT_EQ(r->mesh.materials.size(), 3u);
  const Material& m = r->mesh.materials[0];
  EXPECT_FLOAT_EQ(m.metallic_factor, 0.25f);
  EXPECT_FLOAT_EQ(m.roughness_factor, 0.75f);
  EXPECT_EQ(m.emissive_factor, glm::vec3(4.0f, 2.0f, 0.0f));
  EXPECT_EQ(m.alpha_mode, AlphaMode::mask);
  EXPECT_FLOAT_EQ(m.alpha_cutoff, 0.3f);
  EXPECT_TRUE(m.double_sided);
  EXPECT_FALSE(m.unlit);
  EXPECT_EQ(r->mesh.materials[1].alpha_mode, AlphaMode::blend);
  EXPECT_TRUE(r->mesh.materials[1].unlit);
  // glTF's defaults: metallic 1, roughness 1, no emission, OPAQUE, cutoff 0.5.
  const Material& d = r->mesh.materials[2];
  EXPECT_EQ(d.metallic_factor, 1.0f);
  EXPECT_EQ(d.roughness_factor, 1.0f);
  EXPECT_EQ(d.emissive_factor, glm::vec3(0.0f));
  EXPECT_EQ(d.alpha_mode, AlphaMode::opaque);
  EXPECT_EQ(d.alpha_cutoff, 0.5f);
}

TEST(Materials, TextureTransformMatrixIsTranslationRotationScale) {
  // offset (0.5, 0), rotation pi/2, scale (2, 2): S (u, v) = (2u, 2v); R [cos sin; -sin cos] turns
  // (x, y) into (y, -x); T adds the offset. So (1, 0) -> (2, 0) -> (0, -2) -> (0.5, -2), and
  // (0, 1) -> (0, 2) -> (2, 0) -> (2.5, 0).
  TextureTransform t;
  t.offset = {0.5, 0.0};
  t.rotation = M_PI / 2;
  t.scale = {2.0, 2.0};
  glm::mat3 m;
  ASSERT_TRUE(texture_transform_matrix(t, &m));
  EXPECT_LT(glm::distance(glm::vec2(m * glm::vec3(1, 0, 1)), glm::vec2(0.5f, -2.0f)), 1e-6f);
  EXPECT_LT(glm::distance(glm::vec2(m * glm::vec3(0, 1, 1)), glm::vec2(2.5f, 0.0f)), 1e-6f);
  t.scale = {1e39, 1.0};  // finite as a double, not as a float
  EXPECT_FALSE(texture_transform_matrix(t, &m));
}

TEST(Materials, TextureTransformsReachEveryMapAndABadOneCostsOnlyItsTexture) {
  const Expected<LoadedModel> r = load_with_materials(
      "transforms",
      "[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0,\"extensions\":{\"KHR_texture_transform\":"
      "{\"offset\":[0.25,0.5]}}},\"metallicRoughnessTexture\":{\"index\":0}},\"normalTexture\":{\"index\":0,"
      "\"scale\":0.5,\"extensions\":{\"KHR_texture_transform\":{\"scale\":[1e39,1]}}},\"occlusionTexture\":"
      "{\"index\":0,\"strength\":0.4},\"emissiveTexture\":{\"index\":0,\"extensions\":{\"KHR_texture_transform\":"
      "{\"scale\":[3,3]}}}}]");
  ASSERT_TRUE(r.has_value()) << error_text(r);
  const Material& m = r->mesh.materials[0];
  EXPECT_EQ(r->mesh.textures.size(), 1u);  // one image, decoded once for all its uses
  EXPECT_EQ(m.base_color_texture, 0);
  EXPECT_EQ(glm::vec2(m.base_color_transform * glm::vec3(0, 0, 1)), glm::vec2(0.25f, 0.5f));
  EXPECT_EQ(m.metallic_roughness.texture, 0);
  EXPECT_EQ(m.occlusion.texture, 0);
  EXPECT_FLOAT_EQ(m.occlusion_strength, 0.4f);
  EXPECT_EQ(glm::vec2(m.emissive.transform * glm::vec3(1, 1, 1)), glm::vec2(3.0f, 3.0f));
  EXPECT_EQ(m.normal.texture, -1);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_EQ(r->warnings[0],
            "materials[0].normalTexture.extensions.KHR_texture_transform is not finite numbers; drawn without it");
}

}  // namespace
}  // namespace qv
