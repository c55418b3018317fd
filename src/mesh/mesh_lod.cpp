#include "mesh/mesh_lod.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <unordered_set>

#include <meshoptimizer.h>
#include <glm/geometric.hpp>

#include "mesh/mesh_bounds.h"

namespace qv {
namespace {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "meshoptimizer reads positions as packed float triples");

// A level is worth having when it is this much smaller than what it is made from.
constexpr double kWorthwhileRatio = 1.25;
// A level further than this above its target is dropped.
constexpr double kMissRatio = 1.5;

std::string count_text(std::size_t n) {
  std::string digits = std::to_string(n);
  for (std::size_t i = digits.size(); i > 3; i -= 3) digits.insert(i - 3, ",");
  return digits;
}

std::string percent_text(float fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g%%", 100.0 * fraction);
  return text;
}

// "a", "a and b", "a, b and c"
std::string joined(const std::vector<std::string>& parts) {
  std::string text;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  }
  return text;
}

std::size_t triangles_of(const std::vector<Submesh>& submeshes) {
  std::size_t count = 0;
  for (const Submesh& s : submeshes) count += s.index_count / 3;
  return count;
}

// Simplifies one submesh at a time on a compact copy of the vertices it uses (see mesh_lod.h for why),
// reusing its buffers from one submesh to the next.
class SubmeshSimplifier {
 public:
  explicit SubmeshSimplifier(const MeshData& mesh)
      : mesh_(mesh),
        positions_(mesh.positions),
        normals_(mesh.normals.size() == mesh.positions.size() ? mesh.normals.data() : nullptr),
        local_of_global_(mesh.positions.size(), kUnused) {}

  // Appends the simplified triangles of indices[0, count), drawn with `material`, to `out` and returns
  // meshoptimizer's error in world units. `error_budget` is in world units too.
  float simplify(const std::uint32_t* indices, std::size_t count, int material, std::size_t target_triangles,
                 float error_budget, std::vector<std::uint32_t>& out) {
    if (count / 3 <= target_triangles) {
      out.insert(out.end(), indices, indices + count);
      return 0.0f;
    }
    // Drop the triangles the simplifier turns over where they would show (double-sided materials), and
    // only where no triangle faced against its normals before: a mesh whose normals disagree with its
    // winding keeps what it has.
    bool drop_turned_over = normals_ != nullptr && material >= 0 &&
                            static_cast<std::size_t>(material) < mesh_.materials.size() &&
                            mesh_.materials[static_cast<std::size_t>(material)].double_sided;
    for (std::size_t i = 0; drop_turned_over && i < count; i += 3) drop_turned_over = !turned_over(indices + i);
    local_indices_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      std::uint32_t& local = local_of_global_[indices[i]];
      if (local == kUnused) {
        local = static_cast<std::uint32_t>(global_of_local_.size());
        global_of_local_.push_back(indices[i]);
        local_positions_.push_back(positions_[indices[i]]);
      }
      local_indices_[i] = local;
    }
    const std::size_t vertex_count = local_positions_.size();
    const float extent = meshopt_simplifyScale(&local_positions_[0].x, vertex_count, sizeof(glm::vec3));
    simplified_.resize(count);
    float relative_error = 0.0f;
    const std::size_t kept =
        meshopt_simplify(simplified_.data(), local_indices_.data(), count, &local_positions_[0].x, vertex_count,
                         sizeof(glm::vec3), target_triangles * 3, extent > 0.0f ? error_budget / extent : 0.0f,
                         meshopt_SimplifyLockBorder, &relative_error);
    for (std::size_t i = 0; i < kept; i += 3) {
      const std::uint32_t triangle[3] = {global_of_local_[simplified_[i]], global_of_local_[simplified_[i + 1]],
                                         global_of_local_[simplified_[i + 2]]};
      if (!drop_turned_over || !turned_over(triangle)) out.insert(out.end(), triangle, triangle + 3);
    }
    for (const std::uint32_t global : global_of_local_) local_of_global_[global] = kUnused;
    global_of_local_.clear();
    local_positions_.clear();
    return relative_error * extent;
  }

 private:
  // Facing against its corners' normals. meshoptimizer 0.18 turns a few triangles over where the surface
  // folds (about 1.5% of a UV sphere's; zeux/meshoptimizer#346). Culled, they hide behind the triangles
  // around them; a double-sided material would draw them lit from behind, and dropping them leaves
  // fewer, smaller gaps than that (see tests/mesh/mesh_lod_test.cpp).
  bool turned_over(const std::uint32_t* triangle) const {
    // in double: the slivers a fold makes are too thin for a float cross product's sign
    const glm::dvec3 a(positions_[triangle[0]]), b(positions_[triangle[1]]), c(positions_[triangle[2]]);
    const glm::dvec3 corners =
        glm::dvec3(normals_[triangle[0]]) + glm::dvec3(normals_[triangle[1]]) + glm::dvec3(normals_[triangle[2]]);
    return glm::dot(glm::cross(b - a, c - a), corners) < 0.0;
  }

  static constexpr std::uint32_t kUnused = ~0u;
  const MeshData& mesh_;
  const std::vector<glm::vec3>& positions_;
  const glm::vec3* normals_;                    // nullptr when the mesh has none
  std::vector<std::uint32_t> local_of_global_;  // kUnused outside simplify()
  std::vector<std::uint32_t> global_of_local_;
  std::vector<glm::vec3> local_positions_;
  std::vector<std::uint32_t> local_indices_;
  std::vector<std::uint32_t> simplified_;
};

// Why the simplifier stopped short, when the mesh's make-up explains it (empty when it does not).
std::string stop_reason(const MeshData& mesh, const std::vector<std::uint32_t>& indices, float error, float budget) {
  const std::size_t triangles = indices.size() / 3;
  std::unordered_set<std::uint32_t> vertices(indices.begin(), indices.end());
  struct PositionHash {
    std::size_t operator()(const glm::vec3& p) const {
      std::uint32_t bits[3];
      std::memcpy(bits, &p, sizeof bits);
      return (bits[0] * 73856093u) ^ (bits[1] * 19349663u) ^ (bits[2] * 83492791u);
    }
  };
  std::unordered_set<glm::vec3, PositionHash> positions;
  for (const std::uint32_t v : vertices) positions.insert(mesh.positions[v]);
  // A closed or open connected surface has about half as many corners as triangles; three per triangle
  // means none is shared.
  if (positions.size() * 2 >= triangles * 3) return "its triangles are mostly disconnected";
  if (vertices.size() * 2 >= triangles * 3) {
    return "each triangle has its own vertices (flat shading), which meshoptimizer 0.18 keeps";
  }
  if (error >= 0.9f * budget) return "at the error limit of " + percent_text(kMaxLodErrorOfRadius) + " of the radius";
  return "";
}

struct Source {
  const std::vector<std::uint32_t>* indices;
  const std::vector<Submesh>* submeshes;
  std::size_t triangles;
  float error;  // world units, summed over the cascade
};

}  // namespace

LodSet build_lod_levels(const MeshData& mesh, const std::vector<std::size_t>& targets,
                        const std::atomic<bool>* cancel) {
  const auto cancelled = [cancel] { return cancel && cancel->load(std::memory_order_relaxed); };
  LodSet set;
  // A mesh without submeshes is one run of the default material (as write_glb stores it).
  const std::vector<Submesh> whole{Submesh{0, static_cast<std::uint32_t>(mesh.indices.size()), -1}};
  const std::vector<Submesh>& submeshes = mesh.submeshes.empty() ? whole : mesh.submeshes;
  for (const Submesh& s : submeshes) {
    if (std::size_t{s.first_index} + s.index_count > mesh.indices.size()) {
      set.note = "full mesh (a submesh runs past the indices)";
      return set;
    }
  }
  for (const std::uint32_t index : mesh.indices) {
    if (index >= mesh.positions.size()) {
      set.note = "full mesh (an index is past the vertices)";
      return set;
    }
  }
  const std::size_t triangles = triangles_of(submeshes);
  const float radius = mesh.bounds.radius > 0.0f ? mesh.bounds.radius : bounds_of_points(mesh.positions).radius;

  std::vector<std::size_t> wanted;
  for (const std::size_t target : targets) {
    if (target > 0 && static_cast<double>(target) * kWorthwhileRatio < static_cast<double>(triangles)) {
      wanted.push_back(target);
    }
  }
  std::sort(wanted.begin(), wanted.end(), std::greater<>());
  wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
  if (wanted.empty()) {
    set.note = "full mesh (" + count_text(triangles) + " triangles: few enough)";
    return set;
  }
  if (!(radius > 0.0f) || !std::isfinite(radius)) {
    set.note = "full mesh (no size to measure a simplification's error against)";
    return set;
  }

  const float max_error = kMaxLodErrorOfRadius * radius;
  set.levels.reserve(wanted.size());  // `source` points into the last level made
  SubmeshSimplifier simplifier(mesh);
  Source source{&mesh.indices, &submeshes, triangles, 0.0f};
  std::string failure;
  for (const std::size_t target : wanted) {
    if (static_cast<double>(source.triangles) <= static_cast<double>(target) * kWorthwhileRatio) continue;
    LodLevel level;
    level.submeshes.reserve(source.submeshes->size());
    float error = 0.0f;
    for (const Submesh& s : *source.submeshes) {
      if (cancelled()) return LodSet{{}, "cancelled"};
      // the submesh's share of the target, rounded down so the level stays at or below it
      const std::size_t share = static_cast<std::size_t>(static_cast<double>(target) * (s.index_count / 3) /
                                                         static_cast<double>(source.triangles));
      const auto first = static_cast<std::uint32_t>(level.indices.size());
      error =
          std::max(error, simplifier.simplify(source.indices->data() + s.first_index, s.index_count / 3 * 3, s.material,
                                              share, std::max(0.0f, max_error - source.error), level.indices));
      level.submeshes.push_back(Submesh{first, static_cast<std::uint32_t>(level.indices.size() - first), s.material});
    }
    const std::size_t kept = level.triangle_count();
    if (kept == 0 || static_cast<double>(kept) > kMissRatio * static_cast<double>(target) ||
        static_cast<double>(kept) * kWorthwhileRatio > static_cast<double>(source.triangles)) {
      // Stopping short of this target, the simplifier stops at the same place for every smaller one.
      const std::string reason = kept == 0 ? "" : stop_reason(mesh, *source.indices, source.error + error, max_error);
      if (kept == 0) {
        failure = "simplification would leave no triangle";
      } else if (kept >= source.triangles) {
        failure = "simplification could not reduce it" + (reason.empty() ? "" : ": " + reason);
      } else {
        failure = "simplification could not reduce it enough: from " + count_text(source.triangles) + " to " +
                  count_text(kept) + " triangles for a target of " + count_text(target) +
                  (reason.empty() ? "" : ", " + reason);
      }
      break;
    }
    level.error = (source.error + error) / radius;
    set.levels.push_back(std::move(level));
    const LodLevel& made = set.levels.back();
    source = Source{&made.indices, &made.submeshes, kept, source.error + error};
  }
  if (cancelled()) return LodSet{{}, "cancelled"};

  if (set.levels.empty()) {
    set.note = "full mesh (" + failure + ")";
    return set;
  }
  std::vector<std::string> counts, errors;
  for (const LodLevel& level : set.levels) {
    counts.push_back(count_text(level.triangle_count()));
    errors.push_back(percent_text(level.error));
  }
  set.note = "LOD " + joined(counts) + " triangles (error " + joined(errors) + " of the radius)";
  if (!failure.empty()) set.note += "; no smaller level: " + failure;
  return set;
}

}  // namespace qv
