#include "gltf/extract_lines.h"

#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "gltf/generate_normals.h"
#include "gltf/message_number.h"

namespace qv {
namespace {

// Appends a submesh, or extends the last one when it continues it with the same material.
void add_run(std::vector<Submesh>* runs, std::uint32_t first, std::uint32_t count, int material) {
  if (!runs->empty() && runs->back().material == material &&
      runs->back().first_index + runs->back().index_count == first) {
    runs->back().index_count += count;
    return;
  }
  runs->push_back({first, count, material});
}

}  // namespace

void unroll_lines(int mode, const std::vector<std::uint32_t>& elements, std::vector<std::uint32_t>* pairs) {
  const size_t n = elements.size();
  pairs->clear();
  if (mode == kModeLines) {
    pairs->assign(elements.begin(), elements.begin() + std::ptrdiff_t(n / 2 * 2));
    return;
  }
  if (n < 2) return;
  for (size_t i = 0; i + 1 < n; ++i) pairs->insert(pairs->end(), {elements[i], elements[i + 1]});
  if (mode == kModeLineLoop) pairs->insert(pairs->end(), {elements[n - 1], elements[0]});
}

Expected<void> extract_lines_or_points(const PrimitivePlan& primitive, const MeshInstance& instance,
                                       const ModelPlan& plan, MeshData* mesh) {
  const glm::mat4& world = instance.world;
  const glm::mat3 linear(world);
  const float determinant = glm::determinant(linear);
  glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
  if (!std::isfinite(determinant) || determinant == 0.0f) normal_matrix = linear;
  const size_t base = mesh->positions.size();
  const size_t n = size_t(primitive.vertex_count);

  mesh->positions.resize(base + n);
  glm::vec3* positions = mesh->positions.data() + base;
  read_floats(primitive.position, 3, 0.0f, &positions[0].x);
  for (size_t i = 0; i < n; ++i) {
    positions[i] = glm::vec3(world * glm::vec4(positions[i], 1.0f));
    if (!std::isfinite(positions[i].x) || !std::isfinite(positions[i].y) || !std::isfinite(positions[i].z)) {
      return fail(ErrorKind::bad_input, primitive.where + " (node " + std::to_string(instance.node) +
                                            ").attributes.POSITION: element " + str(i) + " is not finite");
    }
  }
  mesh->normals.resize(base + n, glm::vec3(0.0f));
  if (primitive.normal.count) {
    glm::vec3* normals = mesh->normals.data() + base;
    read_floats(primitive.normal, 3, 0.0f, &normals[0].x);
    for (size_t i = 0; i < n; ++i) normals[i] = safe_normalize(normal_matrix * normals[i]);
  }
  if (plan.any_color) {
    mesh->colors.resize(base + n, glm::vec4(1.0f));
    if (primitive.color.count) read_floats(primitive.color, 4, 1.0f, &mesh->colors[base].x);
  }
  if (plan.any_texcoord) {
    mesh->texcoords.resize(base + n, glm::vec2(0.0f));
    if (primitive.texcoord.count) read_floats(primitive.texcoord, 2, 0.0f, &mesh->texcoords[base].x);
  }

  std::vector<std::uint32_t> elements(size_t(primitive.element_count));
  if (primitive.indexed) {
    read_indices(primitive.indices, elements.data());
    for (size_t i = 0; i < elements.size(); ++i) {
      if (elements[i] >= n) {
        return fail(ErrorKind::bad_input, primitive.where + ".indices: index " + str(elements[i]) + " at position " +
                                              str(i) + " is not below the vertex count " + str(n));
      }
    }
  } else {
    std::iota(elements.begin(), elements.end(), 0u);
  }
  for (std::uint32_t& e : elements) e += std::uint32_t(base);
  if (primitive.mode == kModePoints) {
    const auto first = std::uint32_t(mesh->point_indices.size());
    mesh->point_indices.insert(mesh->point_indices.end(), elements.begin(), elements.end());
    add_run(&mesh->point_submeshes, first, std::uint32_t(elements.size()), primitive.material);
  } else {
    std::vector<std::uint32_t> pairs;
    unroll_lines(primitive.mode, elements, &pairs);
    const auto first = std::uint32_t(mesh->line_indices.size());
    mesh->line_indices.insert(mesh->line_indices.end(), pairs.begin(), pairs.end());
    add_run(&mesh->line_submeshes, first, std::uint32_t(pairs.size()), primitive.material);
  }
  return {};
}

}  // namespace qv
