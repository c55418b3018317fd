// validate_model.h: every check between tinygltf's parse and the first byte we read, in 64-bit
// arithmetic with overflow checks: bufferViews inside their buffers; accessors inside their views with
// stride >= element size and aligned offsets; component type and type valid for each attribute
// semantic (KHR_mesh_quantization widens them); equal counts across a primitive's attributes; sparse
// indices in range and increasing; every reference in range; a node graph where each node has at most
// one parent and no cycle, walked with an explicit stack (no recursion depth to exhaust); and the
// drawn scene's totals against the caps. The result is a plan that extract_mesh.h follows without
// re-checking. Errors name the place: "meshes[0].primitives[1].indices: accessor 7 ends 4096 bytes past
// bufferView 2". Internal to gltf/: includes tinygltf.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/ext/matrix_double4x4.hpp>
#include <glm/ext/matrix_float4x4.hpp>

#include "error/error.h"
#include "gltf/accessor_reader.h"
#include "gltf/load_options.h"
#include "gltf/primitive_mode.h"

namespace qv {

struct PrimitivePlan {
  std::string where;  // "meshes[0].primitives[1]"
  int mode = kModeTriangles;
  int material = -1;
  AccessorLayout position;
  AccessorLayout normal;    // count 0 when absent
  AccessorLayout texcoord;  // count 0 when absent
  AccessorLayout color;     // count 0 when absent
  AccessorLayout tangent;   // count 0 when absent
  AccessorLayout indices;   // count 0 when not indexed
  bool indexed = false;
  std::uint64_t vertex_count = 0;    // elements of POSITION
  std::uint64_t element_count = 0;   // indices, or vertices when not indexed
  std::uint64_t triangle_count = 0;  // after strip/fan conversion; 0 for points and lines
  std::uint64_t line_count = 0;      // segments of LINES, LINE_LOOP, LINE_STRIP
  std::uint64_t point_count = 0;     // POINTS
  bool draws() const { return triangle_count + line_count + point_count > 0; }
};

struct MeshInstance {
  int node = -1;
  int mesh = -1;
  glm::mat4 world{1.0f};
};

// A node of the drawn scene that carries a camera, with its world transform.
struct CameraNode {
  int node = -1;
  int camera = -1;
  glm::dmat4 world{1.0};
};

struct ModelPlan {
  std::vector<std::vector<PrimitivePlan>> meshes;  // [mesh][primitive]
  std::vector<MeshInstance> instances;             // the drawn scene's nodes with a mesh, in walk order
  std::vector<CameraNode> camera_nodes;            // the drawn scene's nodes with a camera, in walk order
  int scene = -1;                                  // -1: no scenes; all root nodes are drawn
  std::uint64_t total_vertices = 0;                // what extraction will produce
  std::uint64_t total_indices = 0;                 // triangle corners
  std::uint64_t total_line_indices = 0;            // 2 per segment
  std::uint64_t total_point_indices = 0;
  bool any_color = false;
  bool any_texcoord = false;
  bool any_tangent = false;  // a triangle primitive with NORMAL and TANGENT (TANGENT alone is ignored)
};

// The plan, or a bad_input error (without the file name). Warnings: primitives that are skipped (too
// few vertices for their mode), attributes ignored.
Expected<ModelPlan> validate_model(const tinygltf::Model& model, const LoadOptions& options,
                                   std::vector<std::string>* warnings);

// The bufferView's bytes for an image (already validated by validate_model), or nullptr.
const std::uint8_t* buffer_view_bytes(const tinygltf::Model& model, int view, std::size_t* size);

}  // namespace qv
