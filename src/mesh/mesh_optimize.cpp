#include "mesh/mesh_optimize.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <meshoptimizer.h>

namespace qv {
namespace {

constexpr std::uint32_t kUnset = ~0u;

template <typename T>
bool empty_or_sized(const std::vector<T>& values, std::size_t count) {
  return values.empty() || values.size() == count;
}

bool indices_in_range(const std::vector<std::uint32_t>& indices, std::size_t vertex_count) {
  return std::all_of(indices.begin(), indices.end(), [&](std::uint32_t i) { return i < vertex_count; });
}

// Every range inside `index_count` and no two overlapping (reordering one must not touch another's).
bool ranges_disjoint(std::vector<Submesh> ranges, std::size_t index_count) {
  std::sort(ranges.begin(), ranges.end(),
            [](const Submesh& a, const Submesh& b) { return a.first_index < b.first_index; });
  std::uint64_t end = 0;
  for (const Submesh& s : ranges) {
    if (s.first_index < end) return false;
    end = std::uint64_t(s.first_index) + s.index_count;
    if (end > index_count) return false;
  }
  return true;
}

bool blended(const MeshData& mesh, int material) {
  return material >= 0 && std::size_t(material) < mesh.materials.size() &&
         mesh.materials[std::size_t(material)].alpha_mode == AlphaMode::blend;
}

// values[i] moves to values[new_index[i]]; new_index is a permutation of 0..n-1.
template <typename T>
void move_vertices(std::vector<T>& values, const std::vector<std::uint32_t>& new_index) {
  if (values.empty()) return;
  std::vector<T> moved(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) moved[new_index[i]] = values[i];
  values.swap(moved);
}

// The triangles of each range in meshoptimizer's vertex cache order. Each range is numbered locally
// first, so a model of many small submeshes costs its index count, not submeshes x vertices.
void order_triangles(MeshData& mesh, const std::vector<Submesh>& ranges) {
  std::vector<std::uint32_t> local_of(mesh.positions.size(), kUnset), global_of, local, ordered;
  for (const Submesh& s : ranges) {
    if (s.index_count < 6 || s.index_count % 3 != 0 || blended(mesh, s.material)) continue;
    std::uint32_t* range = mesh.indices.data() + s.first_index;
    global_of.clear();
    local.resize(s.index_count);
    for (std::uint32_t k = 0; k < s.index_count; ++k) {
      std::uint32_t& id = local_of[range[k]];
      if (id == kUnset) {
        id = static_cast<std::uint32_t>(global_of.size());
        global_of.push_back(range[k]);
      }
      local[k] = id;
    }
    ordered.resize(s.index_count);
    meshopt_optimizeVertexCache(ordered.data(), local.data(), s.index_count, global_of.size());
    for (std::uint32_t k = 0; k < s.index_count; ++k) range[k] = global_of[ordered[k]];
    for (std::uint32_t v : global_of) local_of[v] = kUnset;
  }
}

// New vertex numbers: meshoptimizer's fetch order (first use) over the triangles, then the vertices only
// lines and points use, then the unused ones, each group in its old order.
std::vector<std::uint32_t> vertex_order(const MeshData& mesh) {
  const std::size_t vertex_count = mesh.positions.size();
  std::vector<std::uint32_t> new_index(vertex_count);
  std::uint32_t next = 0;
  if (!mesh.indices.empty())
    next = static_cast<std::uint32_t>(
        meshopt_optimizeVertexFetchRemap(new_index.data(), mesh.indices.data(), mesh.indices.size(), vertex_count));
  else
    std::fill(new_index.begin(), new_index.end(), kUnset);
  for (const std::vector<std::uint32_t>* others : {&mesh.line_indices, &mesh.point_indices})
    for (std::uint32_t i : *others)
      if (new_index[i] == kUnset) new_index[i] = next++;
  for (std::uint32_t& v : new_index)
    if (v == kUnset) v = next++;
  return new_index;
}

}  // namespace

void optimize_for_drawing(MeshData& mesh) {
  const std::size_t n = mesh.positions.size();
  if (n == 0 || mesh.normals.size() != n || !empty_or_sized(mesh.colors, n) || !empty_or_sized(mesh.texcoords, n) ||
      !empty_or_sized(mesh.tangents, n))
    return;
  if (mesh.indices.size() % 3 != 0 || !indices_in_range(mesh.indices, n) || !indices_in_range(mesh.line_indices, n) ||
      !indices_in_range(mesh.point_indices, n))
    return;
  std::vector<Submesh> ranges = mesh.submeshes;
  if (ranges.empty()) ranges.push_back({0, static_cast<std::uint32_t>(mesh.indices.size()), -1});
  if (!ranges_disjoint(ranges, mesh.indices.size())) return;

  order_triangles(mesh, ranges);
  const std::vector<std::uint32_t> new_index = vertex_order(mesh);
  move_vertices(mesh.positions, new_index);
  move_vertices(mesh.normals, new_index);
  move_vertices(mesh.colors, new_index);
  move_vertices(mesh.texcoords, new_index);
  move_vertices(mesh.tangents, new_index);
  for (std::vector<std::uint32_t>* indices : {&mesh.indices, &mesh.line_indices, &mesh.point_indices})
    for (std::uint32_t& i : *indices) i = new_index[i];
}

}  // namespace qv
