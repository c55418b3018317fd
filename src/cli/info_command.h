// info_command.h: `quatview info MODEL [--json]`: what a model holds and what quatview draws of it:
// scenes, nodes, meshes, primitives, drawn vertex and triangle counts, the simplified levels for frames
// while the model turns (mesh/mesh_lod.h), or why there are none, world bounds (bounding box and
// sphere, in the model's units), materials, textures, cameras (field of view in degrees), extensions
// used and required, and the loader's warnings. Exit 0 when the model loads, 2 with the error on `err`
// when it does not or the arguments are wrong. With --json the report is one JSON object on `out`.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace qv {

// `args` are the arguments after `quatview info`. When `err` is std::cerr and stderr is a terminal,
// loading a big file (≥ 16 MB) shows its progress there.
int run_info_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace qv
