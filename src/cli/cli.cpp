#include "cli/cli.h"

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli/compare_command.h"
#include "cli/generate_command.h"
#include "cli/info_command.h"
#include "cli/render_command.h"
#include "cli/rotation_command.h"
#include "cli/standard_streams.h"
#include "cli/trackball_lab_command.h"
#include "text/printable.h"

namespace qv {
namespace {

int dispatch(const std::string& command, const std::vector<std::string>& rest) {
  if (command == "render") return run_render_command(rest, std::cout, std::cerr);
  if (command == "rotation") return run_rotation_command(rest, std::cout, std::cerr);
  if (command == "info") return run_info_command(rest, std::cout, std::cerr);
  if (command == "generate") return run_generate_command(rest, std::cout, std::cerr);
  if (command == "compare") return run_compare_command(rest, std::cout, std::cerr);
  if (command == "trackball-lab") return run_trackball_lab_command(rest, std::cout, std::cerr);
  std::cerr << "quatview: unknown command " << quoted_printable(command) << " (see quatview --help)\n";
  return 2;
}

}  // namespace

int run_cli(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const std::string& command = args.front();
  std::vector<std::string> rest(args.begin() + 1, args.end());
  const std::string who = "quatview " + printable(command, 32);
  int code = 2;
  // The last line of defence: whatever escapes a command is one line and exit 2, never an abort.
  try {
    code = dispatch(command, rest);
  } catch (const std::bad_alloc&) {
    std::cerr << who << ": out of memory (the input asks for more than this machine has)\n";
  } catch (const std::exception& e) {
    std::cerr << who << ": internal error: " << printable(e.what()) << "\n";
  } catch (...) {
    std::cerr << who << ": internal error (an unknown exception)\n";
  }
  return finish_standard_output(code, who);
}

bool is_subcommand(int argc, char** argv) {
  if (argc < 2) return false;
  std::string first = argv[1];
  return first == "render" || first == "rotation" || first == "info" || first == "generate" || first == "compare" ||
         first == "trackball-lab";
}

}  // namespace qv
