// Compressed and quantized files: the Khronos Draco Box, and Duck and BoxTextured packed by Debian's
// gltfpack at test time (-c meshopt, -cc meshopt with filters, -vp quantized positions), each compared
// with its uncompressed source; then corrupt streams and lying counts, refused by name.
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "gltf/load_model.h"
#include "gltf_builder.h"

namespace qv {
namespace {

std::string error_text(const Expected<LoadedModel>& result) { return result ? "loaded" : result.error().message; }

using test::temp_folder;

const std::string kSamples = QUATVIEW_SAMPLES_DIR;

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_all(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string gltfpack(const std::string& input, const std::string& output, const std::string& flags) {
  if (std::string(QUATVIEW_GLTFPACK).empty()) return {};
  const std::string command =
      std::string(QUATVIEW_GLTFPACK) + " " + flags + " -i '" + input + "' -o '" + output + "' > /dev/null 2>&1";
  return std::system(command.c_str()) == 0 ? output : std::string();
}

// A GLB's JSON chunk and BIN chunk, and a GLB rebuilt from them (the JSON padded with spaces).
struct Glb {
  std::string json, bin;
};
Glb split(const std::string& glb) {
  auto u32 = [&](size_t at) {
    return std::uint32_t(std::uint8_t(glb[at])) | std::uint32_t(std::uint8_t(glb[at + 1])) << 8 |
           std::uint32_t(std::uint8_t(glb[at + 2])) << 16 | std::uint32_t(std::uint8_t(glb[at + 3])) << 24;
  };
  const std::uint32_t json_length = u32(12);
  Glb out;
  out.json = glb.substr(20, json_length);
  if (glb.size() > 20 + json_length) out.bin = glb.substr(20 + json_length + 8, u32(20 + json_length));
  return out;
}
std::string join(Glb glb) {
  while (glb.json.size() % 4) glb.json.push_back(' ');
  std::string out;
  auto put = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(char(v >> (8 * i)));
  };
  put(0x46546C67);
  put(2);
  put(std::uint32_t(12 + 8 + glb.json.size() + (glb.bin.empty() ? 0 : 8 + glb.bin.size())));
  put(std::uint32_t(glb.json.size()));
  put(0x4E4F534A);
  out += glb.json;
  if (!glb.bin.empty()) {
    put(std::uint32_t(glb.bin.size()));
    put(0x004E4942);
    out += glb.bin;
  }
  return out;
}

// Every vertex of `packed` has an original vertex within `position_tolerance`, and one of those (a seam
// has several at one place) has texcoords within `uv_tolerance` of the packed texcoords after the packed
// file's texture transform. The original file is the reference; nothing here comes from the decoders.
void expect_same_surface(const MeshData& original, const MeshData& packed, float position_tolerance,
                         float uv_tolerance) {
  ASSERT_EQ(packed.materials.size(), original.materials.size());
  const glm::mat3 transform = packed.materials.empty() ? glm::mat3(1.0f) : packed.materials[0].base_color_transform;
  int far = 0, off = 0;
  for (size_t v = 0; v < packed.positions.size(); ++v) {
    bool near = false, matched = packed.texcoords.empty();
    const glm::vec2 uv =
        packed.texcoords.empty() ? glm::vec2(0.0f) : glm::vec2(transform * glm::vec3(packed.texcoords[v], 1.0f));
    for (size_t o = 0; o < original.positions.size(); ++o) {
      if (glm::distance(packed.positions[v], original.positions[o]) > position_tolerance) continue;
      near = true;
      if (!matched) matched = glm::distance(uv, original.texcoords[o]) <= uv_tolerance;
    }
    far += !near;
    off += !matched;
  }
  EXPECT_EQ(far, 0) << "vertices farther than " << position_tolerance << " from every original vertex";
  EXPECT_EQ(off, 0) << "vertices whose texcoords (after KHR_texture_transform) match no original vertex there";
}

TEST(Compressed, DracoBoxMatchesTheUncompressedBox) {
  const Expected<LoadedModel> draco = load_model(kSamples + "/Box/glTF-Draco/Box.gltf");
  const Expected<LoadedModel> plain = load_model(kSamples + "/Box/glTF-Binary/Box.glb");
  ASSERT_TRUE(draco.has_value() && plain.has_value()) << error_text(draco) << error_text(plain);
  EXPECT_EQ(draco->summary.extensions_required, std::vector<std::string>{"KHR_draco_mesh_compression"});
  EXPECT_EQ(draco->mesh.triangle_count(), 12u);
  EXPECT_EQ(draco->mesh.positions.size(), plain->mesh.positions.size());
  // The Draco box is quantized to 8 bits over [-1.008, 1.008] (its accessor bounds): a step of 0.008.
  EXPECT_LT(glm::distance(draco->mesh.bounds.min, plain->mesh.bounds.min), 0.02f);
  EXPECT_LT(glm::distance(draco->mesh.bounds.max, plain->mesh.bounds.max), 0.02f);
  expect_same_surface(plain->mesh, draco->mesh, 0.02f, 1.0f);
  for (const glm::vec3& n : draco->mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f);
}

struct Variant {
  const char* flags;
  const char* extension;  // the one that must be required
};

TEST(Compressed, GltfpackOutputsMatchTheirSources) {
  const std::string folder = temp_folder("gltfpack_variants");
  for (const char* sample : {"Duck/glTF-Binary/Duck.glb", "BoxTextured/glTF-Binary/BoxTextured.glb"}) {
    const Expected<LoadedModel> original = load_model(kSamples + "/" + sample);
    ASSERT_TRUE(original.has_value()) << error_text(original);
    for (const Variant& variant : {Variant{"-c", "EXT_meshopt_compression"}, Variant{"-cc", "EXT_meshopt_compression"},
                                   Variant{"-vp 12", "KHR_mesh_quantization"}, Variant{"-noq", ""}}) {
      for (const char* suffix : {".glb", ".gltf"}) {
        SCOPED_TRACE(std::string(sample) + " " + variant.flags + " " + suffix);
        const std::string packed_path = gltfpack(kSamples + "/" + sample, folder + "/packed" + suffix, variant.flags);
        if (packed_path.empty()) GTEST_SKIP() << "gltfpack is not installed (apt-get install gltfpack)";
        const Expected<LoadedModel> packed = load_model(packed_path);
        ASSERT_TRUE(packed.has_value()) << error_text(packed);
        EXPECT_EQ(packed->mesh.triangle_count(), original->mesh.triangle_count());
        const auto& required = packed->summary.extensions_required;
        if (*variant.extension) {
          EXPECT_NE(std::find(required.begin(), required.end(), variant.extension), required.end());
        }
        EXPECT_EQ(packed->mesh.textures.size(), original->mesh.textures.size());
        // 12-bit positions at worst: 2^-12 of the extent, with room for rounding.
        expect_same_surface(original->mesh, packed->mesh, 3.0f * original->mesh.bounds.radius / 4096.0f, 2e-3f);
      }
    }
  }
}

// --- bad input ---

std::string packed_duck(const std::string& folder, const char* flags) {
  return gltfpack(kSamples + "/Duck/glTF-Binary/Duck.glb", folder + "/duck.glb", flags);
}

TEST(Compressed, CorruptMeshoptStreamIsRefusedNamingThePrimitive) {
  const std::string folder = temp_folder("meshopt_corrupt");
  const std::string path = packed_duck(folder, "-c");
  if (path.empty()) GTEST_SKIP() << "gltfpack is not installed";
  Glb glb = split(read_all(path));
  // The first compressed view's stream: its header byte (0xa0 for a vertex stream) becomes 0x00.
  std::smatch match;
  ASSERT_TRUE(std::regex_search(glb.json, match,
                                std::regex(R"re("EXT_meshopt_compression":\{"buffer":0,"byteOffset":(\d+))re")));
  const size_t offset = std::stoul(match[1]);
  ASSERT_LT(offset, glb.bin.size());
  glb.bin[offset] = 0;
  write_all(folder + "/corrupt.glb", join(glb));
  const Expected<LoadedModel> result = load_model(folder + "/corrupt.glb");
  EXPECT_FALSE(result.has_value());
  EXPECT_NE(error_text(result).find("meshes[0].primitives[0].attributes."), std::string::npos) << error_text(result);
  EXPECT_NE(error_text(result).find("stream does not decode (meshoptimizer error"), std::string::npos)
      << error_text(result);
}

TEST(Compressed, UnknownMeshoptFilterIsRefused) {
  const std::string folder = temp_folder("meshopt_filter");
  const std::string path = packed_duck(folder, "-cc");
  if (path.empty()) GTEST_SKIP() << "gltfpack is not installed";
  Glb glb = split(read_all(path));
  const size_t at = glb.json.find("\"OCTAHEDRAL\"");
  ASSERT_NE(at, std::string::npos);
  glb.json.replace(at, 12, "\"SPHERICAL\"");
  write_all(folder + "/filter.glb", join(glb));
  const Expected<LoadedModel> result = load_model(folder + "/filter.glb");
  EXPECT_NE(error_text(result).find("filter \"SPHERICAL\" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL"),
            std::string::npos)
      << error_text(result);
}

TEST(Compressed, AccessorLongerThanTheDecodedViewIsRefused) {
  const std::string folder = temp_folder("meshopt_count");
  const std::string path = packed_duck(folder, "-c");
  if (path.empty()) GTEST_SKIP() << "gltfpack is not installed";
  Glb glb = split(read_all(path));
  // The streams decode 2399 vertices; the first accessor over them now claims 2500.
  const std::string from = "\"count\":2399,\"type\"";
  const size_t at = glb.json.find(from);
  ASSERT_NE(at, std::string::npos) << glb.json.substr(0, 900);
  glb.json.replace(at, from.size(), "\"count\":2500,\"type\"");
  write_all(folder + "/count.glb", join(glb));
  const Expected<LoadedModel> result = load_model(folder + "/count.glb");
  EXPECT_FALSE(result.has_value());
  EXPECT_NE(error_text(result).find("meshes[0].primitives[0].attributes."), std::string::npos) << error_text(result);
  EXPECT_NE(error_text(result).find("bytes past bufferView"), std::string::npos) << error_text(result);
}

// The Draco box copied beside its .bin, with `edit` applied to the .gltf or the .bin.
std::string draco_box(const std::string& folder, const std::string& from, const std::string& to, int corrupt_at = -1) {
  std::string gltf = read_all(kSamples + "/Box/glTF-Draco/Box.gltf");
  std::string bin = read_all(kSamples + "/Box/glTF-Draco/Box.bin");
  if (!from.empty()) {
    const size_t at = gltf.find(from);
    EXPECT_NE(at, std::string::npos);
    if (at != std::string::npos) gltf.replace(at, from.size(), to);
  }
  if (corrupt_at >= 0) {
    for (size_t i = size_t(corrupt_at); i < bin.size(); ++i) bin[i] = char(0xA5 ^ i);
  }
  write_all(folder + "/Box.gltf", gltf);
  write_all(folder + "/Box.bin", bin);
  return folder + "/Box.gltf";
}

TEST(Compressed, CorruptDracoStreamIsRefusedNamingThePrimitive) {
  for (int at : {0, 8, 40}) {
    const Expected<LoadedModel> result =
        load_model(draco_box(temp_folder("draco_corrupt" + std::to_string(at)), "", "", at));
    EXPECT_FALSE(result.has_value());
    EXPECT_NE(error_text(result).find("meshes[0].primitives[0]: KHR_draco_mesh_compression: "), std::string::npos)
        << error_text(result);
  }
}

TEST(Compressed, DracoCountsThatDisagreeWithTheAccessorsAreRefused) {
  const std::string vertices = "\"componentType\": 5126,\n      \"count\": 24,";
  Expected<LoadedModel> result =
      load_model(draco_box(temp_folder("draco_vertices"), vertices, "\"componentType\": 5126,\n      \"count\": 20,"));
  EXPECT_NE(error_text(result).find("meshes[0].primitives[0]: KHR_draco_mesh_compression: decoded 24 vertices but"),
            std::string::npos)
      << error_text(result);
  result = load_model(draco_box(temp_folder("draco_indices"), "\"count\": 36,", "\"count\": 30,"));
  EXPECT_NE(error_text(result).find("the stream declares 12 triangles (36 indices) but the indices accessor 0 has 30"),
            std::string::npos)
      << error_text(result);
  result = load_model(draco_box(temp_folder("draco_id"), "\"POSITION\": 1\n", "\"POSITION\": 7\n"));
  EXPECT_NE(error_text(result).find("the stream has no attribute 7 (POSITION)"), std::string::npos)
      << error_text(result);
}

}  // namespace
}  // namespace qv
