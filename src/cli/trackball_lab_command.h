// trackball_lab_command.h: `quatview trackball-lab PATH | --script FILE [--size S] [--radius R] [--json]
// [--out DIR]`: one pointer path through every trackball variant (lab/trackball_lab.h), the measures as a
// table or JSON (report/lab_report.h), and with --out the heat maps and model pictures
// (cli/trackball_lab_pictures.h).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace qv {

// 0 success, 2 bad arguments or input (not an event script, an unknown path, a bad size or radius),
// 3 --out is not a writable folder or a picture cannot be written, 1 no OpenGL for the model pictures.
int run_trackball_lab_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace qv
