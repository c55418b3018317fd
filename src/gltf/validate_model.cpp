// validate_model.cpp: one Validator, one pass over the document in the order the checks depend on
// (bufferViews, accessors, meshes, materials, nodes, the drawn scene's totals), its sections marked.
// Over 500 lines on purpose: every section reads and extends the same state (the plan so far, the
// quantization flag, the first error), which a split into files would have to hand around in public.
#include "gltf/validate_model.h"

#include <algorithm>
#include <cmath>

#include "gltf/document_precheck.h"
#include "gltf/message_number.h"
#include "gltf/node_transform.h"

namespace qv {
namespace {

static_assert(kModePoints == TINYGLTF_MODE_POINTS && kModeLines == TINYGLTF_MODE_LINE &&
                  kModeLineLoop == TINYGLTF_MODE_LINE_LOOP && kModeLineStrip == TINYGLTF_MODE_LINE_STRIP &&
                  kModeTriangles == TINYGLTF_MODE_TRIANGLES && kModeTriangleStrip == TINYGLTF_MODE_TRIANGLE_STRIP &&
                  kModeTriangleFan == TINYGLTF_MODE_TRIANGLE_FAN,
              "glTF's primitive modes as tinygltf numbers them");

// u32 indices address at most 2^32 vertices; no accessor can usefully be longer.
constexpr std::uint64_t kMaxElements = 1ull << 32;
// Primitive instances in the drawn scene (each costs a pass of the loaders' loops, even when skipped).
constexpr std::uint64_t kMaxPrimitiveInstances = 16ull << 20;

bool add_overflows(std::uint64_t a, std::uint64_t b, std::uint64_t* sum) { return __builtin_add_overflow(a, b, sum); }
bool mul_overflows(std::uint64_t a, std::uint64_t b, std::uint64_t* product) {
  return __builtin_mul_overflow(a, b, product);
}

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices are never vertex data we read
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "unknown";
  }
}

class Validator {
 public:
  Validator(const tinygltf::Model& model, const LoadOptions& options, std::vector<std::string>* warnings)
      : model_(model), options_(options), warnings_(warnings) {
    for (const std::string& name : model.extensionsUsed) {
      if (name == "KHR_mesh_quantization") quantization_ = true;
    }
  }

  const std::string& error() const { return error_; }  // the first failure's sentence

  bool run(ModelPlan* plan) {
    return check_buffer_views() && check_meshes(plan) && check_materials() && check_nodes() && walk_scene(plan) &&
           check_totals(plan);
  }

 private:
  bool fail(const std::string& message) {
    error_ = message;
    return false;
  }

  // --- bufferViews ---
  bool check_buffer_views() {
    for (size_t i = 0; i < model_.bufferViews.size(); ++i) {
      const tinygltf::BufferView& view = model_.bufferViews[i];
      const std::string where = "bufferViews[" + str(i) + "]";
      if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size()) {
        return fail(where + ": buffer " + std::to_string(view.buffer) + " does not exist (" +
                    str(model_.buffers.size()) + " buffers)");
      }
      if (view.byteLength == 0) return fail(where + ".byteLength is 0");
      const std::uint64_t size = model_.buffers[size_t(view.buffer)].data.size();
      std::uint64_t end = 0;
      if (add_overflows(view.byteOffset, view.byteLength, &end)) {
        return fail(where + ": byteOffset " + str(view.byteOffset) + " + byteLength " + str(view.byteLength) +
                    " overflows 64 bits");
      }
      if (end > size) {
        return fail(where + " ends " + str(end - size) + " bytes past buffer " + std::to_string(view.buffer) +
                    " (byteOffset " + str(view.byteOffset) + ", byteLength " + str(view.byteLength) + ", buffer " +
                    str(size) + " bytes)");
      }
      if (view.byteStride != 0 && (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0)) {
        return fail(where + ".byteStride " + str(view.byteStride) + " is not a multiple of 4 in [4, 252]");
      }
    }
    return true;
  }

  // A view's range [offset, offset + length) for sparse data, or false.
  bool view_range(int view_index, std::uint64_t offset, std::uint64_t length, std::uint64_t alignment,
                  const std::string& where, const std::uint8_t** data) {
    if (view_index < 0 || size_t(view_index) >= model_.bufferViews.size()) {
      return fail(where + ": bufferView " + std::to_string(view_index) + " does not exist (" +
                  str(model_.bufferViews.size()) + " bufferViews)");
    }
    const tinygltf::BufferView& view = model_.bufferViews[size_t(view_index)];
    std::uint64_t end = 0;
    if (add_overflows(offset, length, &end) || end > view.byteLength) {
      return fail(where + ": " + str(length) + " bytes at offset " + str(offset) + " end past bufferView " +
                  std::to_string(view_index) + " (" + str(view.byteLength) + " bytes)");
    }
    if ((view.byteOffset + offset) % alignment != 0) {
      return fail(where + ": offset " + str(view.byteOffset + offset) + " in its buffer is not a multiple of " +
                  str(alignment));
    }
    *data = model_.buffers[size_t(view.buffer)].data.data() + view.byteOffset + offset;
    return true;
  }

  // --- accessors ---
  bool check_accessor(int index, const std::string& where, AccessorLayout* layout) {
    if (index < 0 || size_t(index) >= model_.accessors.size()) {
      return fail(where + ": accessor " + std::to_string(index) + " does not exist (" + str(model_.accessors.size()) +
                  " accessors)");
    }
    const tinygltf::Accessor& accessor = model_.accessors[size_t(index)];
    const std::string name = where + ": accessor " + std::to_string(index);
    const std::uint64_t size = std::uint64_t(component_size(accessor.componentType));
    if (size == 0) return fail(name + " has invalid componentType " + std::to_string(accessor.componentType));
    const int components = type_components(accessor.type);
    if (components == 0) return fail(name + " has type " + type_name(accessor.type) + ", not a vertex type");
    if (accessor.count == 0) return fail(name + " has count 0");
    if (accessor.count > kMaxElements) return fail(name + " has count " + str(accessor.count) + ", over 2^32");
    if (accessor.normalized &&
        (accessor.componentType == kComponentFloat || accessor.componentType == kComponentUnsignedInt)) {
      return fail(name + " is normalized " + component_name(accessor.componentType) + ", which glTF does not allow");
    }
    const std::uint64_t element = size * std::uint64_t(components);
    *layout = {};
    layout->count = accessor.count;
    layout->component_type = accessor.componentType;
    layout->components = components;
    layout->normalized = accessor.normalized;
    layout->stride = element;
    if (accessor.bufferView >= 0) {
      if (size_t(accessor.bufferView) >= model_.bufferViews.size()) {
        return fail(name + ": bufferView " + std::to_string(accessor.bufferView) + " does not exist (" +
                    str(model_.bufferViews.size()) + " bufferViews)");
      }
      const tinygltf::BufferView& view = model_.bufferViews[size_t(accessor.bufferView)];
      const std::string view_name = "bufferView " + std::to_string(accessor.bufferView);
      const std::uint64_t stride = view.byteStride ? view.byteStride : element;
      if (stride < element) {
        return fail(name + " has " + str(element) + "-byte elements but " + view_name + "'s byteStride is " +
                    str(stride));
      }
      if (accessor.byteOffset % size != 0) {
        return fail(name + " byteOffset " + str(accessor.byteOffset) + " is not a multiple of its " + str(size) +
                    "-byte component");
      }
      if (view.byteOffset % size != 0 || stride % size != 0) {
        return fail(name + ": " + view_name + " offset " + str(view.byteOffset) + " or stride " + str(stride) +
                    " is not a multiple of its " + str(size) + "-byte component");
      }
      std::uint64_t span = 0, end = 0;
      if (mul_overflows(stride, accessor.count - 1, &span) || add_overflows(span, element, &span) ||
          add_overflows(span, accessor.byteOffset, &end)) {
        return fail(name + " (byteOffset " + str(accessor.byteOffset) + ", count " + str(accessor.count) +
                    ") overflows 64 bits");
      }
      if (end > view.byteLength) {
        return fail(name + " ends " + str(end - view.byteLength) + " bytes past " + view_name);
      }
      layout->stride = static_cast<std::size_t>(stride);
      layout->base = model_.buffers[size_t(view.buffer)].data.data() + view.byteOffset + accessor.byteOffset;
    }
    if (accessor.sparse.isSparse) {
      const auto& sparse = accessor.sparse;
      if (sparse.count < 1 || std::uint64_t(sparse.count) > accessor.count) {
        return fail(name + " sparse.count " + std::to_string(sparse.count) + " is not in [1, " + str(accessor.count) +
                    "]");
      }
      const int index_type = sparse.indices.componentType;
      if (index_type != kComponentUnsignedByte && index_type != kComponentUnsignedShort &&
          index_type != kComponentUnsignedInt) {
        return fail(name + " sparse.indices.componentType " + std::to_string(index_type) +
                    " is not an unsigned integer type");
      }
      if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
        return fail(name + " has a negative sparse byteOffset");
      }
      const std::uint64_t index_size = std::uint64_t(component_size(index_type));
      const std::uint64_t n = std::uint64_t(sparse.count);
      if (!view_range(sparse.indices.bufferView, std::uint64_t(sparse.indices.byteOffset), n * index_size, index_size,
                      name + " sparse.indices", &layout->sparse_indices) ||
          !view_range(sparse.values.bufferView, std::uint64_t(sparse.values.byteOffset), n * element, size,
                      name + " sparse.values", &layout->sparse_values)) {
        return false;
      }
      layout->sparse_count = n;
      layout->sparse_index_type = index_type;
      std::uint64_t previous = 0;
      for (std::uint64_t s = 0; s < n; ++s) {
        const std::uint64_t value = read_unsigned(layout->sparse_indices + s * index_size, index_type);
        if (value >= accessor.count) {
          return fail(name + " sparse index " + str(value) + " at position " + str(s) + " is not below count " +
                      str(accessor.count));
        }
        if (s > 0 && value <= previous) {
          return fail(name + " sparse indices are not strictly increasing at position " + str(s));
        }
        previous = value;
      }
    }
    return true;
  }

  // Component types and types glTF allows per semantic (core spec 3.7.2.1, KHR_mesh_quantization).
  bool check_semantic(const std::string& semantic, const AccessorLayout& layout, const std::string& where,
                      int accessor) {
    const int type = layout.component_type;
    const bool normalized = layout.normalized;
    const bool is_float = type == kComponentFloat;
    bool type_ok = false, core = false;
    int components_min = 0, components_max = 0;
    if (semantic == "POSITION") {
      components_min = components_max = 3;
      core = is_float;
      type_ok = core || type == kComponentByte || type == kComponentUnsignedByte || type == kComponentShort ||
                type == kComponentUnsignedShort;
    } else if (semantic == "NORMAL") {
      components_min = components_max = 3;
      core = is_float;
      type_ok = core || ((type == kComponentByte || type == kComponentShort) && normalized);
    } else if (semantic == "TEXCOORD_0") {
      components_min = components_max = 2;
      core = is_float || ((type == kComponentUnsignedByte || type == kComponentUnsignedShort) && normalized);
      type_ok = core || type == kComponentByte || type == kComponentShort || type == kComponentUnsignedByte ||
                type == kComponentUnsignedShort;
    } else if (semantic == "TANGENT") {
      components_min = components_max = 4;
      core = is_float;
      type_ok = core || ((type == kComponentByte || type == kComponentShort) && normalized);
    } else if (semantic == "COLOR_0") {
      components_min = 3;
      components_max = 4;
      core = type_ok = is_float || ((type == kComponentUnsignedByte || type == kComponentUnsignedShort) && normalized);
    }
    const std::string name = where + ": accessor " + std::to_string(accessor);
    if (layout.components < components_min || layout.components > components_max) {
      return fail(
          name + " is " + type_name(model_.accessors[size_t(accessor)].type) + ", but " + semantic + " must be " +
          (components_min == components_max ? "VEC" + std::to_string(components_min) : std::string("VEC3 or VEC4")));
    }
    if (!type_ok || (!core && !quantization_)) {
      return fail(name + " has " + (normalized ? "normalized " : "") + component_name(type) + " components, which " +
                  semantic + " cannot have" + (type_ok ? " without KHR_mesh_quantization" : ""));
    }
    return true;
  }

  // --- meshes ---
  bool check_meshes(ModelPlan* plan) {
    plan->meshes.resize(model_.meshes.size());
    for (size_t m = 0; m < model_.meshes.size(); ++m) {
      const tinygltf::Mesh& mesh = model_.meshes[m];
      for (size_t p = 0; p < mesh.primitives.size(); ++p) {
        const tinygltf::Primitive& primitive = mesh.primitives[p];
        PrimitivePlan out;
        out.where = "meshes[" + str(m) + "].primitives[" + str(p) + "]";
        out.mode = primitive.mode < 0 ? kModeTriangles : primitive.mode;
        if (out.mode > kModeTriangleFan)
          return fail(out.where + ".mode " + std::to_string(out.mode) + " is not a glTF mode");
        if (primitive.material < -1 ||
            (primitive.material >= 0 && size_t(primitive.material) >= model_.materials.size())) {
          return fail(out.where + ".material: material " + std::to_string(primitive.material) + " does not exist (" +
                      str(model_.materials.size()) + " materials)");
        }
        out.material = primitive.material;
        const auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end()) return fail(out.where + " has no POSITION attribute");
        // Every attribute is checked, even those we do not draw: a file that lies anywhere is refused.
        for (const auto& [semantic, accessor] : primitive.attributes) {
          const std::string where = out.where + ".attributes." + semantic;
          AccessorLayout layout;
          if (!check_accessor(accessor, where, &layout)) return false;
          AccessorLayout* target = nullptr;
          if (semantic == "POSITION") target = &out.position;
          if (semantic == "NORMAL") target = &out.normal;
          if (semantic == "TEXCOORD_0") target = &out.texcoord;
          if (semantic == "COLOR_0") target = &out.color;
          if (semantic == "TANGENT") target = &out.tangent;
          if (!target) continue;
          if (!check_semantic(semantic, layout, where, accessor)) return false;
          *target = layout;
        }
        out.vertex_count = out.position.count;
        for (const auto& [semantic, accessor] : primitive.attributes) {
          const std::uint64_t count = model_.accessors[size_t(accessor)].count;
          if (count != out.vertex_count) {
            return fail(out.where + ".attributes." + semantic + ": accessor " + std::to_string(accessor) + " has " +
                        str(count) + " elements but POSITION has " + str(out.vertex_count));
          }
        }
        out.element_count = out.vertex_count;
        if (primitive.indices >= 0 || primitive.indices < -1) {
          const std::string where = out.where + ".indices";
          if (!check_accessor(primitive.indices, where, &out.indices)) return false;
          const int type = out.indices.component_type;
          if (out.indices.components != 1 ||
              (type != kComponentUnsignedByte && type != kComponentUnsignedShort && type != kComponentUnsignedInt) ||
              out.indices.normalized) {
            return fail(where + ": accessor " + std::to_string(primitive.indices) + " is " +
                        (out.indices.normalized ? "normalized " : "") + component_name(type) + " " +
                        type_name(model_.accessors[size_t(primitive.indices)].type) +
                        ", but indices must be unsigned byte, short or int SCALAR");
          }
          out.indexed = true;
          out.element_count = out.indices.count;
        }
        switch (out.mode) {
          case kModeTriangles: out.triangle_count = out.element_count / 3; break;
          case kModeTriangleStrip:
          case kModeTriangleFan: out.triangle_count = out.element_count >= 3 ? out.element_count - 2 : 0; break;
          case kModeLines: out.line_count = out.element_count / 2; break;
          case kModeLineStrip: out.line_count = out.element_count >= 2 ? out.element_count - 1 : 0; break;
          case kModeLineLoop: out.line_count = out.element_count >= 2 ? out.element_count : 0; break;
          default: out.point_count = out.element_count;  // POINTS
        }
        plan->meshes[m].push_back(out);
      }
    }
    return true;
  }

  bool check_materials() {
    for (size_t i = 0; i < model_.materials.size(); ++i) {
      const auto& factor = model_.materials[i].pbrMetallicRoughness.baseColorFactor;
      if (factor.size() != 4) {
        return fail("materials[" + str(i) + "].pbrMetallicRoughness.baseColorFactor has " + str(factor.size()) +
                    " numbers, needs 4");
      }
      for (double value : factor) {
        if (!std::isfinite(value)) {
          return fail("materials[" + str(i) + "].pbrMetallicRoughness.baseColorFactor has a non-finite number");
        }
      }
    }
    return true;
  }

  // --- nodes: references, one parent each, no cycles ---
  bool check_nodes() {
    const size_t n = model_.nodes.size();
    parent_.assign(n, -1);
    for (size_t i = 0; i < n; ++i) {
      const tinygltf::Node& node = model_.nodes[i];
      const std::string where = "nodes[" + str(i) + "]";
      if (node.mesh < -1 || (node.mesh >= 0 && size_t(node.mesh) >= model_.meshes.size())) {
        return fail(where + ".mesh: mesh " + std::to_string(node.mesh) + " does not exist (" +
                    str(model_.meshes.size()) + " meshes)");
      }
      if (node.camera < -1 || (node.camera >= 0 && size_t(node.camera) >= model_.cameras.size())) {
        return fail(where + ".camera: camera " + std::to_string(node.camera) + " does not exist (" +
                    str(model_.cameras.size()) + " cameras)");
      }
      for (int child : node.children) {
        if (child < 0 || size_t(child) >= n) {
          return fail(where + ".children: node " + std::to_string(child) + " does not exist (" + str(n) + " nodes)");
        }
        if (size_t(child) == i) return fail(where + " is its own child");
        if (parent_[size_t(child)] != -1) {
          return fail("nodes[" + std::to_string(child) + "] has two parents: nodes[" +
                      std::to_string(parent_[size_t(child)]) + "] and nodes[" + str(i) + "]");
        }
        parent_[size_t(child)] = int(i);
      }
    }
    // With at most one parent each, a node is in a cycle exactly when following parents never reaches
    // a root. Mark nodes known to reach a root so the whole check stays linear.
    std::vector<char> state(n, 0);  // 0 unknown, 1 on the current path, 2 reaches a root
    std::vector<int> path;
    for (size_t start = 0; start < n; ++start) {
      path.clear();
      int node = int(start);
      while (node != -1 && state[size_t(node)] == 0) {
        state[size_t(node)] = 1;
        path.push_back(node);
        node = parent_[size_t(node)];
      }
      if (node != -1 && state[size_t(node)] == 1) {
        return fail("nodes[" + std::to_string(node) + "] is its own ancestor (the node hierarchy has a cycle)");
      }
      for (int visited : path) state[size_t(visited)] = 2;
    }
    return true;
  }

  bool walk_scene(ModelPlan* plan) {
    std::vector<int> roots;
    if (model_.defaultScene >= 0 || !model_.scenes.empty()) {
      const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (size_t(scene) >= model_.scenes.size()) {
        return fail("scene: scene " + std::to_string(scene) + " does not exist (" + str(model_.scenes.size()) +
                    " scenes)");
      }
      plan->scene = scene;
      const std::string where = "scenes[" + std::to_string(scene) + "].nodes";
      std::vector<char> listed(model_.nodes.size(), 0);
      for (int node : model_.scenes[size_t(scene)].nodes) {
        if (node < 0 || size_t(node) >= model_.nodes.size()) {
          return fail(where + ": node " + std::to_string(node) + " does not exist (" + str(model_.nodes.size()) +
                      " nodes)");
        }
        if (parent_[size_t(node)] != -1) {
          return fail(where + ": node " + std::to_string(node) + " is a child of node " +
                      std::to_string(parent_[size_t(node)]) + ", not a root");
        }
        if (listed[size_t(node)]) return fail(where + ": node " + std::to_string(node) + " is listed twice");
        listed[size_t(node)] = 1;
        roots.push_back(node);
      }
    } else {
      for (size_t i = 0; i < model_.nodes.size(); ++i) {
        if (parent_[i] == -1) roots.push_back(int(i));
      }
      if (!model_.meshes.empty()) warnings_->push_back("the file has no scenes; drawing every root node");
    }
    // Depth-first with an explicit stack: hierarchies from the wild can be thousands deep.
    struct Item {
      int node;
      glm::dmat4 parent_world;
    };
    std::vector<Item> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      const tinygltf::Node& node = model_.nodes[size_t(item.node)];
      const Expected<glm::dmat4> local = node_local_matrix(node.matrix, node.translation, node.rotation, node.scale);
      if (!local) return fail("nodes[" + std::to_string(item.node) + "]." + local.error().message);
      const glm::dmat4 world = item.parent_world * *local;
      if (node.mesh >= 0) plan->instances.push_back({item.node, node.mesh, glm::mat4(world)});
      if (node.camera >= 0) plan->camera_nodes.push_back({item.node, node.camera, world});
      for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
        stack.push_back({*child, world});
      }
    }
    return true;
  }

  bool check_totals(ModelPlan* plan) {
    // Counted from per-mesh sizes first, so a million nodes of a mesh with a hundred thousand line
    // primitives is refused here rather than walked (the loop below is instances x primitives).
    std::uint64_t primitive_instances = 0;
    for (const MeshInstance& instance : plan->instances)
      primitive_instances += plan->meshes[size_t(instance.mesh)].size();
    if (primitive_instances > kMaxPrimitiveInstances) {
      return fail("the drawn scene has " + str(primitive_instances) + " primitives after instancing, over the cap of " +
                  str(kMaxPrimitiveInstances));
    }
    std::vector<char> warned(model_.meshes.size(), 0);
    std::uint64_t read_vertices = 0;
    for (const MeshInstance& instance : plan->instances) {
      for (const PrimitivePlan& primitive : plan->meshes[size_t(instance.mesh)]) {
        if (!primitive.draws()) {
          if (!warned[size_t(instance.mesh)]) {
            static const char* const kNames[] = {"points",    "lines",          "line loop",   "line strip",
                                                 "triangles", "triangle strip", "triangle fan"};
            warnings_->push_back(primitive.where + ": " + kNames[primitive.mode] + " with too few vertices (" +
                                 str(primitive.element_count) + "); skipped");
          }
          continue;
        }
        if (primitive.triangle_count == 0) {  // lines and points: vertices as they are, no normals made
          plan->total_vertices += primitive.vertex_count;
          read_vertices += primitive.vertex_count;
          plan->total_line_indices += primitive.line_count * 2;
          plan->total_point_indices += primitive.point_count;
          plan->any_color |= primitive.color.count > 0;
          plan->any_texcoord |= primitive.texcoord.count > 0;
          continue;
        }
        const bool flat = !primitive.normal.count && options_.missing_normals == NormalMode::flat;
        plan->total_vertices += flat ? primitive.triangle_count * 3 : primitive.vertex_count;
        // Flat normals first read the shared vertices, so those count against the cap too.
        read_vertices += primitive.vertex_count;
        plan->total_indices += primitive.triangle_count * 3;
        plan->any_color |= primitive.color.count > 0;
        plan->any_texcoord |= primitive.texcoord.count > 0;
        plan->any_tangent |= primitive.tangent.count > 0 && primitive.normal.count > 0;
      }
      warned[size_t(instance.mesh)] = 1;
    }
    const std::uint64_t vertex_cap = std::min<std::uint64_t>(options_.max_vertices, 0xFFFFFFFFull);
    const std::uint64_t index_cap = std::min<std::uint64_t>(options_.max_indices, 0xFFFFFFFFull);
    if (std::max(plan->total_vertices, read_vertices) > vertex_cap) {
      return fail("the scene has " + str(std::max(plan->total_vertices, read_vertices)) +
                  " vertices, over the cap of " + str(vertex_cap));
    }
    if (plan->total_line_indices + plan->total_point_indices > index_cap) {
      return fail("the drawn scene has " + str(plan->total_line_indices / 2) + " line segments and " +
                  str(plan->total_point_indices) + " points after instancing, over the cap of " + str(index_cap) +
                  " indices");
    }
    if (plan->total_indices > index_cap) {
      return fail("the drawn scene has " + str(plan->total_indices / 3) +
                  " triangles after instancing, over the cap of " + str(index_cap / 3) + " triangles");
    }
    return true;
  }

  const tinygltf::Model& model_;
  const LoadOptions& options_;
  std::vector<std::string>* warnings_;
  std::string error_;
  bool quantization_ = false;
  std::vector<int> parent_;
};

}  // namespace

Expected<ModelPlan> validate_model(const tinygltf::Model& model, const LoadOptions& options,
                                   std::vector<std::string>* warnings) {
  ModelPlan plan;
  Validator validator(model, options, warnings);
  if (!validator.run(&plan)) return qv::fail(ErrorKind::bad_input, validator.error());
  return plan;
}

const std::uint8_t* buffer_view_bytes(const tinygltf::Model& model, int view, std::size_t* size) {
  if (view < 0 || size_t(view) >= model.bufferViews.size()) return nullptr;
  const tinygltf::BufferView& bv = model.bufferViews[size_t(view)];
  *size = bv.byteLength;
  return model.buffers[size_t(bv.buffer)].data.data() + bv.byteOffset;
}

}  // namespace qv
