// shapes.h: procedural models — the bundled default model and benchmark inputs.
//
// Frame: glTF's. +Y is up, the front of an asset faces +Z, right-handed, so a pilot sitting in the
// aircraft looking forward (+Z) with the head up (+Y) has +X on the left (port) and -X on the right
// (starboard). Units are metres. Triangles are counter-clockwise seen from outside, normals unit length
// and outward. Materials carry the colour (linear RGBA base colour factors); no COLOR_0, no textures.
#pragma once

#include <cstddef>

#include "mesh/mesh_data.h"

namespace qv {

// The default model: a toy aircraft 2 m long (nose tip at z = +1, tail at z ≈ -1), 2 m wingspan,
// built from 7 closed, flat-shaded parts (every triangle has its own three vertices, so normals are
// crisp) whose colours make any view's orientation readable:
//   fuselage top and sides white, belly charcoal, tail cap grey; nose cone magenta (+Z, the front);
//   port wing (+X) magenta and starboard wing (-X) turquoise; a tall yellow fin on top at the rear (+Y,
//   the top); a near-black canopy on top at the front; grey tailplanes. No part is red, green or blue:
//   those are the axes' colours (x, y, z), and a red or green wing could be taken for an axis.
// One submesh per material, in the order of kAircraftMaterialNames.
MeshData make_aircraft();

// Material names of make_aircraft(), in material-index order.
inline constexpr const char* kAircraftMaterialNames[] = {"body",           "belly", "tail_cap", "nose",     "port_wing",
                                                         "starboard_wing", "fin",   "canopy",   "tailplane"};

// A unit sphere at the origin, indexed, with smooth normals (normal = position): stacks s ≥ 2 and 2s
// slices, the smallest s with 4·s·(s − 1) ≥ min_triangles, so the count is at least what was asked and
// within a few per mille of it for large requests. One submesh, one grey material.
// Precondition: min_triangles ≤ kMaxSphereTriangles (asserted).
inline constexpr std::size_t kMaxSphereTriangles = 100'000'000;
MeshData make_uv_sphere(std::size_t min_triangles);

// A torus around the z axis: its centre circle of radius 1 in the xy plane, its tube tube_ratio thick
// (radius), `segments` steps along the ring and `sides` around the tube, smooth normals, one material of
// `color` (linear RGBA). The gimbal rings' mesh.
MeshData make_torus(float tube_ratio, int segments, int sides, glm::vec4 color);

}  // namespace qv
