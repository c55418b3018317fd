// compare_command.h: `quatview compare A.png B.png [--diff D.png] [--json] [--threshold ...]`: two PNG files
// compared as `render --reference` compares (cli/picture_comparison.h); B is the reference.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace qv {

// 0 the pictures match, 4 they differ (the difference image written to --diff only then), 2 a missing,
// unreadable or non-PNG file or pictures of different sizes, 3 the difference image cannot be written.
int run_compare_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace qv
