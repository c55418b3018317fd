#include "mesh_properties.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <numeric>
#include <utility>

#include <glm/geometric.hpp>

namespace qv::test {
namespace {

using Key = std::array<std::uint32_t, 3>;

Key key_of(const glm::vec3& p) {
  Key key;
  std::memcpy(key.data(), &p.x, sizeof(float));
  std::memcpy(key.data() + 1, &p.y, sizeof(float));
  std::memcpy(key.data() + 2, &p.z, sizeof(float));
  return key;
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

glm::vec3 corner(const MeshData& mesh, std::size_t t, int k) {
  return mesh.positions[mesh.indices[3 * t + static_cast<std::size_t>(k)]];
}

glm::vec3 winding_normal(const MeshData& mesh, std::size_t t) {
  const glm::vec3 a = corner(mesh, t, 0);
  return glm::cross(corner(mesh, t, 1) - a, corner(mesh, t, 2) - a);
}

Parts closed_parts(const MeshData& mesh) {
  // Weld by exact position: flat shading duplicates vertices, but a part's copies are bit-identical.
  std::map<Key, std::size_t> ids;
  std::vector<std::size_t> point_of_vertex(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    point_of_vertex[v] = ids.emplace(key_of(mesh.positions[v]), ids.size()).first->second;
  }
  std::vector<std::size_t> parent(ids.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  std::map<std::pair<std::size_t, std::size_t>, int> directed_edges;
  const std::size_t triangles = mesh.indices.size() / 3;
  for (std::size_t t = 0; t < triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = point_of_vertex[mesh.indices[3 * t + k]];
      const std::size_t b = point_of_vertex[mesh.indices[3 * t + (k + 1) % 3]];
      ++directed_edges[{a, b}];
      parent[find_root(parent, a)] = find_root(parent, b);
    }
  }
  Parts parts;
  parts.closed = true;
  for (const auto& [edge, count] : directed_edges) {
    const auto reverse = directed_edges.find({edge.second, edge.first});
    if (count != 1 || reverse == directed_edges.end() || reverse->second != 1) parts.closed = false;
  }
  std::map<std::size_t, double> volume_of_root;
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::dvec3 a(corner(mesh, t, 0)), b(corner(mesh, t, 1)), c(corner(mesh, t, 2));
    volume_of_root[find_root(parent, point_of_vertex[mesh.indices[3 * t]])] += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  for (const auto& [root, volume] : volume_of_root) parts.signed_volumes.push_back(volume);
  return parts;
}

std::size_t unmatched_edges(const MeshData& mesh) {
  std::map<std::pair<Key, Key>, long> directed_edges;
  for (std::size_t t = 0; t < mesh.indices.size() / 3; ++t) {
    for (int k = 0; k < 3; ++k) {
      ++directed_edges[{key_of(corner(mesh, t, k)), key_of(corner(mesh, t, (k + 1) % 3))}];
    }
  }
  std::size_t unmatched = 0;
  for (const auto& [edge, count] : directed_edges) {
    const auto reverse = directed_edges.find({edge.second, edge.first});
    const long reverse_count = reverse == directed_edges.end() ? 0 : reverse->second;
    if (count > reverse_count) unmatched += static_cast<std::size_t>(count - reverse_count);
  }
  return unmatched;
}

}  // namespace qv::test
