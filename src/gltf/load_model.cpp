#include "gltf/load_model.h"

#include <cmath>
#include <exception>
#include <new>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "gltf/decode_draco.h"
#include "gltf/decode_meshopt.h"
#include "gltf/document_precheck.h"
#include "gltf/extract_materials.h"
#include "gltf/extract_mesh.h"
#include "gltf/glb_container.h"
#include "gltf/model_folder.h"
#include "gltf/tinygltf_parse.h"
#include "gltf/tinygltf_stubs.h"
#include "gltf/validate_model.h"
#include "mesh/mesh_bounds.h"

namespace qv {
namespace {

// Progress milestones: parsing takes about as long as extraction for a big binary model.
constexpr float kParsed = 0.45f;
constexpr float kValidated = 0.5f;
constexpr float kExtracted = 0.95f;

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string file_name_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void report(const LoadOptions& options, float fraction) {
  if (options.progress) options.progress(fraction);
}

bool cancelled(const LoadOptions& options) { return options.cancel && options.cancel->load(); }

// Each camera at its first node in the drawn scene: the rotation of the node's world matrix with the
// scale divided out (Gram-Schmidt, so shear cannot skew it), and its translation.
void place_cameras(const ModelPlan& plan, ModelSummary* summary) {
  for (const CameraNode& placed : plan.camera_nodes) {
    if (placed.camera < 0 || size_t(placed.camera) >= summary->cameras.size()) continue;
    CameraSummary& camera = summary->cameras[size_t(placed.camera)];
    if (camera.placed) continue;
    const glm::dvec3 x = glm::dvec3(placed.world[0]), y = glm::dvec3(placed.world[1]);
    const glm::dvec3 ux = glm::normalize(x);
    const glm::dvec3 uy = glm::normalize(y - glm::dot(y, ux) * ux);
    const glm::dquat rotation = glm::quat_cast(glm::dmat3(ux, uy, glm::cross(ux, uy)));
    if (!std::isfinite(rotation.w) || !std::isfinite(rotation.x) || !std::isfinite(rotation.y) ||
        !std::isfinite(rotation.z)) {
      continue;  // a degenerate node (scale 0): the camera stays unplaced
    }
    camera.placed = true;
    camera.node = placed.node;
    camera.position = glm::dvec3(placed.world[3]);
    camera.rotation = glm::normalize(rotation);
  }
}

void summarise_document(const tinygltf::Model& model, ModelSummary* summary) {
  summary->scene_count = int(model.scenes.size());
  summary->node_count = int(model.nodes.size());
  summary->mesh_count = int(model.meshes.size());
  summary->primitive_count = 0;
  for (const tinygltf::Mesh& mesh : model.meshes) summary->primitive_count += int(mesh.primitives.size());
  summary->material_count = int(model.materials.size());
  summary->texture_count = int(model.textures.size());
  summary->image_count = int(model.images.size());
  for (const tinygltf::Camera& camera : model.cameras) {
    CameraSummary out;
    out.name = camera.name;
    out.type = camera.type;
    if (camera.type == "perspective") {
      out.yfov_deg = camera.perspective.yfov * 180.0 / M_PI;
      out.aspect_ratio = camera.perspective.aspectRatio;
      out.znear = camera.perspective.znear;
      out.zfar = camera.perspective.zfar;
    } else {
      out.xmag = camera.orthographic.xmag;
      out.ymag = camera.orthographic.ymag;
      out.znear = camera.orthographic.znear;
      out.zfar = camera.orthographic.zfar;
    }
    summary->cameras.push_back(out);
  }
}

// Everything after the bytes are in memory. `file` holds them and is released as soon as tinygltf has
// copied what it needs, so the file and the output never coexist with tinygltf's copy.
Expected<LoadedModel> load_bytes(FileBytes* file, const std::uint8_t* bytes, std::size_t size, const std::string& name,
                                 const ModelFolder& folder, const LoadOptions& options) {
  LoadedModel result;
  // Every error names the file.
  const auto refuse = [&](const std::string& message) { return qv::fail(ErrorKind::bad_input, name + ": " + message); };
  const auto named = [&](const Error& error) { return fail_with_prefix(name + ": ", error); };
  const std::uint64_t budget = options.max_bytes > size ? options.max_bytes - size : 0;
  const bool glb = has_glb_magic(bytes, size);
  GlbChunks chunks;
  std::string_view json;
  if (glb) {
    Expected<GlbChunks> split = split_glb(bytes, size);
    if (!split) return named(split.error());
    chunks = *split;
    json = chunks.json;
    result.summary.container = "glb";
  } else {
    if (size == 0) return refuse("the file is empty");
    json = std::string_view(reinterpret_cast<const char*>(bytes), size);
    result.summary.container = "gltf";
  }
  const Expected<DocumentFacts> checked =
      precheck_document(json, glb ? &chunks : nullptr, folder, budget, &result.warnings);
  if (!checked) return named(checked.error());
  const DocumentFacts& facts = *checked;
  result.summary.generator = facts.generator;
  result.summary.extensions_used = facts.extensions_used;
  result.summary.extensions_required = facts.extensions_required;
  if (!glb && facts.has_data_uri_buffers) result.summary.container = "gltf (embedded)";
  if (cancelled(options)) return refuse("loading cancelled");

  // Buffers that only decoding fills get a stub tinygltf accepts (tinygltf_stubs.h).
  std::vector<std::uint8_t> stubbed;
  std::vector<std::size_t> borrowed_views;
  if (needs_stubs(facts)) {
    Expected<std::vector<std::uint8_t>> stub =
        stub_for_tinygltf(json, glb ? &chunks : nullptr, facts.fallback_buffers, &borrowed_views);
    if (!stub) return named(stub.error());
    stubbed = std::move(*stub);
    bytes = stubbed.data();
    size = stubbed.size();
  }
  tinygltf::Model model;
  if (Expected<void> parsed = parse_with_tinygltf(bytes, size, glb, folder, budget - facts.buffer_bytes, &model);
      !parsed) {
    return named(parsed.error());
  }
  if (file) *file = FileBytes{};
  std::vector<std::uint8_t>().swap(stubbed);
  for (std::size_t accessor : borrowed_views) {
    if (accessor < model.accessors.size()) model.accessors[accessor].bufferView = -1;
  }
  if (Expected<void> decoded = decode_meshopt_views(facts.fallback_buffers, &model); !decoded) {
    return named(decoded.error());
  }
  if (Expected<void> decoded = decode_draco_primitives(budget - facts.buffer_bytes, &model); !decoded) {
    return named(decoded.error());
  }
  summarise_document(model, &result.summary);
  report(options, kParsed);
  if (cancelled(options)) return refuse("loading cancelled");

  const Expected<ModelPlan> validated = validate_model(model, options, &result.warnings);
  if (!validated) return named(validated.error());
  const ModelPlan& plan = *validated;
  result.summary.drawn_scene = plan.scene;
  place_cameras(plan, &result.summary);
  report(options, kValidated);

  MeshData mesh;
  auto progress = [&](float done) { report(options, kValidated + (kExtracted - kValidated) * done); };
  const Expected<int> drawn = extract_geometry(model, plan, options, progress, &mesh);
  if (!drawn) return named(drawn.error());
  result.summary.drawn_primitive_count = *drawn;
  extract_materials(model, options, &mesh, &result.warnings);
  mesh.bounds = bounds_of_points(mesh.positions);
  // Finite coordinates near FLT_MAX still overflow the sphere's radius; the camera could not frame it.
  if (!std::isfinite(mesh.bounds.radius)) return refuse("the scene's extent overflows float (coordinates too large)");
  if (mesh.indices.empty() && mesh.line_indices.empty() && mesh.point_indices.empty()) {
    result.warnings.push_back("the scene has nothing to draw");
  }
  result.summary.vertex_count = mesh.positions.size();
  result.summary.triangle_count = mesh.triangle_count();
  result.summary.line_count = mesh.line_count();
  result.summary.point_count = mesh.point_count();
  result.summary.decoded_texture_count = int(mesh.textures.size());
  result.mesh = std::move(mesh);
  report(options, 1.0f);
  return result;
}

// The loader's allocations follow sizes a file declares (checked against the caps first); whatever still
// throws, tinygltf included, ends here as an error naming the file.
Expected<LoadedModel> guarded(const std::string& name, const std::function<Expected<LoadedModel>()>& body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return fail(ErrorKind::bad_input, name + ": out of memory");
  } catch (const std::exception& exception) {
    return fail(ErrorKind::bad_input, name + ": " + exception.what());
  }
}

}  // namespace

Expected<LoadedModel> load_model(const std::string& path, const LoadOptions& options) {
  return guarded(path, [&]() -> Expected<LoadedModel> {
    report(options, 0.0f);
    // The folder first, the file relative to it: everything the model reads comes from that one folder.
    const ModelFolder folder(folder_of(path));
    Expected<FileBytes> file = folder.read_model_file(file_name_of(path), options.max_bytes);
    if (!file) return fail_with_prefix(path + ": ", file.error());
    return load_bytes(&*file, file->data.get(), file->size, path, folder, options);
  });
}

Expected<LoadedModel> load_model_from_memory(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                                             const LoadOptions& options) {
  return guarded(name, [&] { return load_bytes(nullptr, bytes, size, name, ModelFolder(""), options); });
}

}  // namespace qv
