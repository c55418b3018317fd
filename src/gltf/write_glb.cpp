#include "gltf/write_glb.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>
#include <vector>

#include <tiny_gltf.h>
#include <glm/common.hpp>

#include "fileio/atomic_file.h"
#include "gltf/primitive_mode.h"

namespace qv {
namespace {

constexpr int kArrayBuffer = 34962;            // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;     // GL_ELEMENT_ARRAY_BUFFER
constexpr std::uint32_t kMaxU16Index = 65534;  // 65535 is primitive restart, forbidden by glTF
// tinygltf serialises byte offsets and lengths through int
constexpr std::uint64_t kMaxBufferBytes = static_cast<std::uint64_t>(std::numeric_limits<int>::max());

tl::unexpected<Error> refuse(const std::string& message) { return fail(ErrorKind::bad_input, message); }

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// --- Validation: every refusal is one sentence naming the offending element ---

Expected<void> validate(const MeshData& mesh) {
  const std::size_t vertex_count = mesh.positions.size();
  if (mesh.indices.empty() || vertex_count == 0) return refuse("the mesh has no triangles to write");
  if (mesh.indices.size() % 3 != 0) {
    return refuse("the index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3");
  }
  const std::pair<std::size_t, const char*> counts[] = {{mesh.normals.size(), "normals"},
                                                        {mesh.colors.size(), "colours"},
                                                        {mesh.texcoords.size(), "texture coordinates"}};
  for (const auto& [count, name] : counts) {
    if (count != 0 && count != vertex_count) {
      return refuse(std::string("the mesh has ") + std::to_string(count) + " " + name + " for " +
                    std::to_string(vertex_count) + " positions");
    }
  }
  for (std::size_t i = 0; i < vertex_count; ++i) {
    if (!finite(mesh.positions[i])) return refuse("position " + std::to_string(i) + " is not finite");
  }
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    const glm::vec3& n = mesh.normals[i];
    const float length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    // glTF requires unit normals; 1e-3 tolerates float rounding of any normalised input
    if (!finite(n) || !(std::fabs(length - 1.0f) <= 1e-3f)) {
      return refuse("normal " + std::to_string(i) + " is not unit length");
    }
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= vertex_count) {
      return refuse("index " + std::to_string(i) + " refers to vertex " + std::to_string(mesh.indices[i]) +
                    " but there are only " + std::to_string(vertex_count));
    }
  }
  for (std::size_t s = 0; s < mesh.submeshes.size(); ++s) {
    const Submesh& submesh = mesh.submeshes[s];
    const std::uint64_t end = std::uint64_t{submesh.first_index} + submesh.index_count;
    if (submesh.index_count == 0 || submesh.index_count % 3 != 0 || submesh.first_index % 3 != 0 ||
        end > mesh.indices.size()) {
      return refuse("submesh " + std::to_string(s) + " is not a whole run of triangles within the indices");
    }
    if (submesh.material < -1 || submesh.material >= static_cast<int>(mesh.materials.size())) {
      return refuse("submesh " + std::to_string(s) + " uses material " + std::to_string(submesh.material) +
                    " but there are only " + std::to_string(mesh.materials.size()));
    }
  }
  if (!mesh.textures.empty()) return refuse("writing textures is not supported");
  for (const Material& material : mesh.materials) {
    if (material.base_color_texture >= 0) return refuse("writing textures is not supported");
  }
  return {};
}

// --- Buffer layout ---

// Appends raw bytes as one tightly packed bufferView, 4-byte aligned as glTF requires of vertex data.
template <typename T>
int append_view(tinygltf::Model& model, const std::vector<T>& values, int target) {
  std::vector<unsigned char>& data = model.buffers[0].data;
  while (data.size() % 4 != 0) data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = values.size() * sizeof(T);
  view.target = target;
  const auto* first = reinterpret_cast<const unsigned char*>(values.data());
  data.insert(data.end(), first, first + view.byteLength);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int append_accessor(tinygltf::Model& model, int view, std::size_t byte_offset, int component_type, int type,
                    std::size_t count) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = byte_offset;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

std::vector<double> to_doubles(const glm::vec4& v) { return {v.x, v.y, v.z, v.w}; }

tinygltf::Model build_model(const MeshData& mesh) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "quatview";
  model.buffers.emplace_back();

  tinygltf::Primitive shared;
  shared.mode = kModeTriangles;
  {
    const int view = append_view(model, mesh.positions, kArrayBuffer);
    const int accessor =
        append_accessor(model, view, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, mesh.positions.size());
    glm::vec3 low = mesh.positions.front(), high = low;
    for (const glm::vec3& p : mesh.positions) {
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
    // the float values widened exactly, so min/max match the stored data bit for bit as the spec asks
    model.accessors[accessor].minValues = {low.x, low.y, low.z};
    model.accessors[accessor].maxValues = {high.x, high.y, high.z};
    shared.attributes["POSITION"] = accessor;
  }
  if (!mesh.normals.empty()) {
    const int view = append_view(model, mesh.normals, kArrayBuffer);
    shared.attributes["NORMAL"] =
        append_accessor(model, view, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, mesh.normals.size());
  }
  if (!mesh.colors.empty()) {
    const int view = append_view(model, mesh.colors, kArrayBuffer);
    shared.attributes["COLOR_0"] =
        append_accessor(model, view, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, mesh.colors.size());
  }
  if (!mesh.texcoords.empty()) {
    const int view = append_view(model, mesh.texcoords, kArrayBuffer);
    shared.attributes["TEXCOORD_0"] =
        append_accessor(model, view, 0, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, mesh.texcoords.size());
  }

  // One index view for all primitives; each primitive's accessor starts at its submesh's first index.
  std::uint32_t max_index = 0;
  for (std::uint32_t index : mesh.indices) max_index = std::max(max_index, index);
  const bool short_indices = max_index <= kMaxU16Index;
  int index_view = 0;
  std::size_t index_size = 0;
  if (short_indices) {
    const std::vector<std::uint16_t> narrow(mesh.indices.begin(), mesh.indices.end());
    index_view = append_view(model, narrow, kElementArrayBuffer);
    index_size = sizeof(std::uint16_t);
  } else {
    index_view = append_view(model, mesh.indices, kElementArrayBuffer);
    index_size = sizeof(std::uint32_t);
  }
  const int index_type = short_indices ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

  std::vector<Submesh> submeshes = mesh.submeshes;
  if (submeshes.empty()) submeshes.push_back(Submesh{0, static_cast<std::uint32_t>(mesh.indices.size()), -1});
  tinygltf::Mesh gltf_mesh;
  for (const Submesh& submesh : submeshes) {
    tinygltf::Primitive primitive = shared;
    primitive.indices = append_accessor(model, index_view, submesh.first_index * index_size, index_type,
                                        TINYGLTF_TYPE_SCALAR, submesh.index_count);
    primitive.material = submesh.material;
    gltf_mesh.primitives.push_back(primitive);
  }
  model.meshes.push_back(gltf_mesh);

  for (const Material& material : mesh.materials) {
    tinygltf::Material out;
    out.name = material.name;
    out.pbrMetallicRoughness.baseColorFactor = to_doubles(material.base_color_factor);
    out.pbrMetallicRoughness.metallicFactor = 0.0;
    out.pbrMetallicRoughness.roughnessFactor = 0.6;
    out.doubleSided = material.double_sided;
    if (material.base_color_factor.a < 1.0f) out.alphaMode = "BLEND";
    model.materials.push_back(out);
  }

  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return model;
}

std::uint64_t payload_bytes(const MeshData& mesh) {
  const std::uint64_t n = mesh.positions.size();
  return n * (sizeof(glm::vec3) * (1 + (mesh.normals.empty() ? 0 : 1)) + (mesh.colors.empty() ? 0 : sizeof(glm::vec4)) +
              (mesh.texcoords.empty() ? 0 : sizeof(glm::vec2))) +
         std::uint64_t{mesh.indices.size()} * sizeof(std::uint32_t);
}

}  // namespace

Expected<std::string> encode_glb(const MeshData& mesh) {
  if (Expected<void> valid = validate(mesh); !valid) return fail(valid.error());
  if (payload_bytes(mesh) > kMaxBufferBytes - 64) {
    return refuse("the mesh is too large for one .glb (more than 2 GiB of vertex and index data)");
  }
  // tinygltf's writer may throw (nlohmann::json); its exceptions end here, as errors.
  try {
    const tinygltf::Model model = build_model(mesh);
    std::ostringstream stream(std::ios::binary);
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/false, /*writeBinary=*/true) || !stream) {
      return refuse("tinygltf could not serialise the model");
    }
    return stream.str();
  } catch (const std::bad_alloc&) {
    return refuse("out of memory while encoding the .glb");
  } catch (const std::exception& e) {
    return refuse(std::string("encoding the .glb failed: ") + e.what());
  }
}

Expected<void> write_glb(const MeshData& mesh, const std::string& path) {
  // Atomic: a failed or interrupted write leaves an existing .glb as it was.
  return encode_glb(mesh).and_then(
      [&](const std::string& bytes) { return write_file_atomically(path, bytes, ".glb"); });
}

}  // namespace qv
