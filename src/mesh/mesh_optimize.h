// mesh_optimize.h: the drawing order of a MeshData. A renderer reuses a shaded vertex only while it is
// recent (a GPU's post-transform cache, llvmpipe's batches of indices), so a triangle list in scan order
// shades each vertex up to six times. meshoptimizer's vertex cache order (per submesh) for the triangles,
// then its vertex fetch order: vertices renumbered in the order the triangles first use them, so nearby
// triangles read nearby memory. tests/bench/vertex_order_bench measures what it buys on llvmpipe.
#pragma once

#include "mesh/mesh_data.h"

namespace qv {

// Reorders in place and changes nothing that is drawn: every submesh keeps its index range, its material
// and the same triangles (each triangle keeps its own vertex order, so its winding), lines and points keep
// their segments and points, and every vertex keeps its position, normal, colour, texcoord and tangent
// together. Vertices no index uses are kept, after the used ones. Submeshes of BLEND materials keep their
// triangle order (blending depends on it); a mesh whose arrays or indices break MeshData's rules (an
// index out of range, an attribute array of another length, triangle ranges outside the indices or
// overlapping) is left as it is.
void optimize_for_drawing(MeshData& mesh);

}  // namespace qv
