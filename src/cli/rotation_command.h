// rotation_command.h: `quatview rotation ...`, the command-line face of src/math (docs/rotation.md is the
// contract). Subcommands (rotation_subcommands.h, one file each): convert, compose, apply, change-basis,
// interpolate, about-axis, flops, quat; a table by default (numbers rounded, report/text_number.h), JSON with
// --json (%.17g, parsing back to the same doubles). No NaN is ever printed.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace qv {

// args: everything after `quatview rotation`. Returns the exit code: 0 success (and for --help, which
// prints the usage on out), 2 bad input with one line on err (no arguments: the usage on err, exit 2).
int run_rotation_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// The usage text printed by --help.
const char* rotation_usage();

}  // namespace qv
