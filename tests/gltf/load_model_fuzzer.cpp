// libFuzzer target over load -> validate -> extract (load_model_from_memory), built and run by
// scripts/fuzz (the fuzz preset) under ASan + UBSan. Beyond "no crash", a model that loads must be
// well formed: every index (triangle, line, point) addresses a vertex, every normal is unit (or zero on
// a line or point without NORMAL), the bounds are finite, and an error is one line that names the input.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "gltf/load_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  qv::LoadOptions options;
  // Small caps keep each run fast and inside libFuzzer's memory limit; the checks are the same.
  options.max_bytes = 64ull << 20;
  options.max_vertices = 1u << 20;
  options.max_indices = 3u << 20;
  options.max_texture_pixels = 1u << 20;
  options.max_model_texture_pixels = 4u << 20;
  const qv::Expected<qv::LoadedModel> result = qv::load_model_from_memory(data, size, "fuzz", options);
  if (!result.has_value()) {
    if (result.error().message.rfind("fuzz: ", 0) != 0 || result.error().message.find('\n') != std::string::npos) {
      std::fprintf(stderr, "malformed error: %s\n", result.error().message.c_str());
      std::abort();
    }
    return 0;
  }
  const qv::MeshData& mesh = result->mesh;
  if (mesh.normals.size() != mesh.positions.size() || mesh.indices.size() % 3 != 0) std::abort();
  if (mesh.line_indices.size() % 2 != 0) std::abort();
  for (const auto* list : {&mesh.indices, &mesh.line_indices, &mesh.point_indices}) {
    for (std::uint32_t index : *list) {
      if (index >= mesh.positions.size()) std::abort();
    }
  }
  // Unit, or exactly zero: the vertices of lines and points without NORMAL (drawn unlit).
  for (const glm::vec3& n : mesh.normals) {
    const float length = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    if (!(std::fabs(length - 1.0f) < 1e-3f) && length != 0.0f) std::abort();
  }
  if (!std::isfinite(mesh.bounds.radius)) std::abort();
  return 0;
}
