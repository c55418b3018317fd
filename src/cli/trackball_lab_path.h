// trackball_lab_path.h: the pointer path `quatview trackball-lab` replays, from a recorded event script:
// its first left-button drag (press, moves, release), in the coordinates of the 3D viewport the script's
// last "view" line before the drag names (else its "size", else 800x800 window units).
#pragma once

#include <string>

#include "error/error.h"
#include "lab/pointer_path.h"

namespace qv {

// A bad_input error when the file is not an event script or has no left-button drag.
Expected<PointerPath> pointer_path_from_script(const std::string& path);

}  // namespace qv
