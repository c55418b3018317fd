#include "viewer/empty_scene_text.h"

namespace qv {

std::string empty_scene_text(const ModelSummary& s) {
  if (s.triangle_count > 0 || s.line_count > 0 || s.point_count > 0) return "";
  const std::string nothing = "Nothing to draw: ";
  if (s.scene_count == 0 && s.node_count == 0) return nothing + "the file has no scene and no nodes.";
  if (s.mesh_count == 0) return nothing + "the file has no meshes, so no node of its scene has geometry.";
  if (s.drawn_primitive_count == 0)
    return nothing + "no node of the drawn scene (scene " + std::to_string(s.drawn_scene) + ") uses any of its " +
           std::to_string(s.primitive_count) + " primitive(s) with geometry.";
  return nothing +
         "the scene's primitives have no triangles, lines or points left (the Model panel's warnings say "
         "which were skipped).";
}

}  // namespace qv
