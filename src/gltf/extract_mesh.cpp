#include "gltf/extract_mesh.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "gltf/extract_lines.h"
#include "gltf/generate_normals.h"
#include "gltf/message_number.h"

namespace qv {
namespace {

bool cancelled(const LoadOptions& options) { return options.cancel && options.cancel->load(); }

// Triangle-list indices (relative to the primitive) from the primitive's elements.
void triangulate(int mode, const std::vector<std::uint32_t>& elements, std::uint32_t* out) {
  const size_t n = elements.size();
  size_t k = 0;
  if (mode == kModeTriangleStrip) {
    for (size_t i = 0; i + 2 < n; ++i) {
      // Odd triangles of a strip swap their first two vertices to keep the winding (spec 3.7.2.1).
      const bool odd = i % 2 == 1;
      out[k++] = elements[odd ? i + 1 : i];
      out[k++] = elements[odd ? i : i + 1];
      out[k++] = elements[i + 2];
    }
  } else {  // fan
    for (size_t i = 1; i + 1 < n; ++i) {
      out[k++] = elements[0];
      out[k++] = elements[i];
      out[k++] = elements[i + 1];
    }
  }
}

bool same_layout(const AccessorLayout& a, const AccessorLayout& b) {
  return a.base == b.base && a.count == b.count && a.stride == b.stride && a.component_type == b.component_type &&
         a.components == b.components && a.normalized == b.normalized && a.sparse_count == b.sparse_count &&
         a.sparse_indices == b.sparse_indices && a.sparse_values == b.sparse_values;
}

// Primitives of one mesh often share their vertex accessors and differ only in indices and material
// (one primitive per material). Their vertices are read once per instance; only generated normals, which
// depend on each primitive's own triangles, force a private copy.
bool shares_vertices(const PrimitivePlan& a, const PrimitivePlan& b) {
  return a.normal.count > 0 && b.normal.count > 0 && same_layout(a.position, b.position) &&
         same_layout(a.normal, b.normal) && same_layout(a.color, b.color) && same_layout(a.texcoord, b.texcoord) &&
         same_layout(a.tangent, b.tangent);
}

std::size_t hash_layout(const AccessorLayout& a) {
  std::size_t h = std::hash<const void*>()(a.base);
  for (std::uint64_t v : {std::uint64_t(a.count), std::uint64_t(a.stride), std::uint64_t(a.component_type),
                          std::uint64_t(a.sparse_count)}) {
    h ^= std::hash<std::uint64_t>()(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  }
  return h;
}

// For each primitive of a mesh, the earlier primitive (with triangles) whose vertices it shares, or -1.
// Found once per mesh through a hash of the layouts, so a mesh of 200 000 primitives costs 200 000
// lookups, not 2 * 10^10 comparisons.
std::vector<int> shared_vertex_sources(const std::vector<PrimitivePlan>& primitives) {
  std::vector<int> source(primitives.size(), -1);
  std::unordered_multimap<std::size_t, int> seen;
  for (std::size_t p = 0; p < primitives.size(); ++p) {
    const PrimitivePlan& primitive = primitives[p];
    if (primitive.triangle_count == 0 || primitive.normal.count == 0) continue;
    const std::size_t h = hash_layout(primitive.position) ^ (hash_layout(primitive.normal) * 3) ^
                          (hash_layout(primitive.color) * 5) ^ (hash_layout(primitive.texcoord) * 7) ^
                          (hash_layout(primitive.tangent) * 11);
    const auto [first, last] = seen.equal_range(h);
    for (auto it = first; it != last && source[p] < 0; ++it)
      if (shares_vertices(primitives[size_t(it->second)], primitive)) source[p] = it->second;
    if (source[p] < 0) seen.emplace(h, int(p));
  }
  return source;
}

// Appends a submesh, or extends the last one when it has the same material and ends where this one
// starts: a million instances of one triangle become one draw call, not a million.
void add_submesh(MeshData* mesh, std::uint32_t first_index, std::uint32_t index_count, int material, bool blended) {
  // BLEND primitives stay apart: each is sorted back to front on its own.
  if (!mesh->submeshes.empty() && !blended) {
    Submesh& last = mesh->submeshes.back();
    if (last.material == material && last.first_index + last.index_count == first_index) {
      last.index_count += index_count;
      return;
    }
  }
  mesh->submeshes.push_back({first_index, index_count, material});
}

}  // namespace

Expected<int> extract_geometry(const tinygltf::Model& model, const ModelPlan& plan, const LoadOptions& options,
                               const std::function<void(float)>& progress, MeshData* mesh) {
  mesh->positions.reserve(plan.total_vertices);
  mesh->normals.reserve(plan.total_vertices);
  if (plan.any_color) mesh->colors.reserve(plan.total_vertices);
  if (plan.any_texcoord) mesh->texcoords.reserve(plan.total_vertices);
  if (plan.any_tangent) mesh->tangents.reserve(plan.total_vertices);
  mesh->indices.reserve(plan.total_indices);
  mesh->line_indices.reserve(plan.total_line_indices);
  mesh->point_indices.reserve(plan.total_point_indices);
  int drawn_primitives = 0;
  std::vector<std::uint32_t> elements;  // strips and fans only
  std::vector<std::vector<int>> sources(plan.meshes.size());
  for (size_t m = 0; m < plan.meshes.size(); ++m) sources[m] = shared_vertex_sources(plan.meshes[m]);
  std::vector<size_t> bases;  // this instance's: where each primitive's vertices start

  for (const MeshInstance& instance : plan.instances) {
    const glm::mat4& world = instance.world;
    const bool identity = world == glm::mat4(1.0f);
    const glm::mat3 linear(world);
    const float determinant = glm::determinant(linear);
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    // A singular node (scale 0) has no inverse; its normals keep the linear part's direction.
    if (!std::isfinite(determinant) || determinant == 0.0f) normal_matrix = linear;
    const bool flip = determinant < 0.0f;
    const std::vector<PrimitivePlan>& primitives = plan.meshes[size_t(instance.mesh)];
    const std::vector<int>& source = sources[size_t(instance.mesh)];
    bases.assign(primitives.size(), 0);

    for (size_t p = 0; p < primitives.size(); ++p) {
      const PrimitivePlan& primitive = primitives[p];
      if (!primitive.draws()) continue;
      if (cancelled(options)) {
        return fail(ErrorKind::bad_input, "loading cancelled");
      }
      if (primitive.triangle_count == 0) {
        if (Expected<void> drawn = extract_lines_or_points(primitive, instance, plan, mesh); !drawn) {
          return fail(drawn.error());
        }
        ++drawn_primitives;
        continue;
      }
      auto where = [&] { return primitive.where + " (node " + std::to_string(instance.node) + ")"; };
      size_t base = mesh->positions.size();
      const size_t n = size_t(primitive.vertex_count);
      const bool has_normals = primitive.normal.count > 0;
      const bool reused = source[p] >= 0;
      if (reused) base = bases[size_t(source[p])];
      bases[p] = base;
      glm::vec3* positions = nullptr;
      glm::vec3* normals = nullptr;

      // --- vertices, straight into the output (once per shared set) ---
      if (!reused) {
        mesh->positions.resize(base + n);
        positions = mesh->positions.data() + base;
        read_floats(primitive.position, 3, 0.0f, &positions[0].x);
        for (size_t i = 0; i < n; ++i) {
          if (!identity) positions[i] = glm::vec3(world * glm::vec4(positions[i], 1.0f));
          if (!std::isfinite(positions[i].x) || !std::isfinite(positions[i].y) || !std::isfinite(positions[i].z)) {
            return fail(ErrorKind::bad_input, where() + ".attributes.POSITION: element " + str(i) + " is not finite");
          }
        }
        mesh->normals.resize(base + n);
        normals = mesh->normals.data() + base;
        if (has_normals) {
          read_floats(primitive.normal, 3, 0.0f, &normals[0].x);
          for (size_t i = 0; i < n; ++i)
            normals[i] = safe_normalize(identity ? normals[i] : normal_matrix * normals[i]);
        }
        if (plan.any_color) {
          mesh->colors.resize(base + n, glm::vec4(1.0f));
          if (primitive.color.count) read_floats(primitive.color, 4, 1.0f, &mesh->colors[base].x);
        }
        if (plan.any_texcoord) {
          mesh->texcoords.resize(base + n, glm::vec2(0.0f));
          if (primitive.texcoord.count) read_floats(primitive.texcoord, 2, 0.0f, &mesh->texcoords[base].x);
        }
        if (plan.any_tangent) {
          // Lines and points before this primitive added vertices without tangents: (0,0,0,0) is "none".
          mesh->tangents.resize(base + n, glm::vec4(0.0f));
          if (primitive.tangent.count && has_normals) {
            glm::vec4* tangents = mesh->tangents.data() + base;
            read_floats(primitive.tangent, 4, 0.0f, &tangents[0].x);
            // A tangent follows the surface (the linear part, not the normal matrix); a mirroring node
            // also mirrors the bitangent, so the handedness flips with the determinant's sign.
            const float handedness_sign = flip ? -1.0f : 1.0f;
            for (size_t i = 0; i < n; ++i) {
              const glm::vec3 raw = identity ? glm::vec3(tangents[i]) : linear * glm::vec3(tangents[i]);
              const float largest = std::max({std::fabs(raw.x), std::fabs(raw.y), std::fabs(raw.z)});
              const float w = (tangents[i].w < 0.0f ? -1.0f : 1.0f) * handedness_sign;
              // A zero or non-finite tangent is none: that vertex falls back to the derivative frame.
              tangents[i] =
                  largest > 0.0f && std::isfinite(largest) ? glm::vec4(safe_normalize(raw), w) : glm::vec4(0.0f);
            }
          }
        }
      }

      // --- indices (relative to base until the end) ---
      const size_t first_index = mesh->indices.size();
      const size_t index_count = size_t(primitive.triangle_count) * 3;
      const size_t element_count = size_t(primitive.element_count);
      std::uint32_t* raw = nullptr;
      if (primitive.mode == kModeTriangles) {
        mesh->indices.resize(first_index + std::max(index_count, element_count));
        raw = mesh->indices.data() + first_index;
      } else {
        elements.resize(element_count);
        raw = elements.data();
      }
      if (primitive.indexed) {
        read_indices(primitive.indices, raw);
        for (size_t i = 0; i < element_count; ++i) {
          if (raw[i] >= n) {
            return fail(ErrorKind::bad_input, primitive.where + ".indices: index " + str(raw[i]) + " at position " +
                                                  str(i) + " is not below the vertex count " + str(n));
          }
        }
      } else {
        std::iota(raw, raw + element_count, 0u);
      }
      if (primitive.mode != kModeTriangles) {
        mesh->indices.resize(first_index + index_count);
        triangulate(primitive.mode, elements, mesh->indices.data() + first_index);
      }
      mesh->indices.resize(first_index + index_count);  // drops a TRIANGLES tail that is not a triangle
      std::uint32_t* indices = mesh->indices.data() + first_index;
      if (flip) {
        for (size_t t = 0; t < index_count; t += 3) std::swap(indices[t + 1], indices[t + 2]);
      }

      // --- normals the file does not have ---
      if (!has_normals && options.missing_normals == NormalMode::flat) {
        // Unshare: every corner becomes its own vertex, so each face keeps its own normal.
        const std::vector<glm::vec3> shared(positions, positions + n);
        std::vector<glm::vec4> shared_colors;
        std::vector<glm::vec2> shared_texcoords;
        if (plan.any_color) shared_colors.assign(mesh->colors.begin() + base, mesh->colors.end());
        if (plan.any_texcoord) shared_texcoords.assign(mesh->texcoords.begin() + base, mesh->texcoords.end());
        mesh->positions.resize(base + index_count);
        mesh->normals.resize(base + index_count);
        if (plan.any_color) mesh->colors.resize(base + index_count);
        if (plan.any_texcoord) mesh->texcoords.resize(base + index_count);
        // No NORMAL: the spec ignores TANGENT, so the unshared corners have none ((0,0,0,0) already).
        if (plan.any_tangent) mesh->tangents.resize(base + index_count, glm::vec4(0.0f));
        for (size_t k = 0; k < index_count; ++k) {
          const std::uint32_t v = indices[k];
          mesh->positions[base + k] = shared[v];
          if (plan.any_color) mesh->colors[base + k] = shared_colors[v];
          if (plan.any_texcoord) mesh->texcoords[base + k] = shared_texcoords[v];
          indices[k] = std::uint32_t(k);
        }
        for (size_t k = 0; k < index_count; k += 3) {
          const glm::vec3 face =
              face_normal(mesh->positions[base + k], mesh->positions[base + k + 1], mesh->positions[base + k + 2]);
          mesh->normals[base + k] = mesh->normals[base + k + 1] = mesh->normals[base + k + 2] = face;
        }
      } else if (!has_normals) {
        smooth_normals(positions, n, indices, index_count, normals);
      }
      for (size_t k = 0; k < index_count; ++k) indices[k] += std::uint32_t(base);

      const bool blended = primitive.material >= 0 && model.materials[size_t(primitive.material)].alphaMode == "BLEND";
      add_submesh(mesh, std::uint32_t(first_index), std::uint32_t(index_count), primitive.material, blended);
      ++drawn_primitives;
      if (progress && plan.total_indices) progress(float(double(mesh->indices.size()) / double(plan.total_indices)));
    }
  }
  if (plan.any_tangent) mesh->tangents.resize(mesh->positions.size(), glm::vec4(0.0f));  // trailing lines, points
  return drawn_primitives;
}

}  // namespace qv
