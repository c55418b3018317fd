#include "app/cli.h"

#include <iostream>
#include <string>
#include <vector>

#include "app/generate_command.h"
#include "app/info_command.h"
#include "app/render_command.h"
#include "app/rotation_command.h"

namespace qv {

int run_cli(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  const std::string& command = args.front();
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (command == "render") return run_render_command(rest, std::cout, std::cerr);
  if (command == "rotation") return run_rotation_command(rest, std::cout, std::cerr);
  if (command == "info") return run_info_command(rest, std::cout, std::cerr);
  if (command == "generate") return run_generate_command(rest, std::cout, std::cerr);
  std::cerr << "quatview: unknown command '" << command << "' (see quatview --help)\n";
  return 2;
}

bool is_subcommand(int argc, char** argv) {
  if (argc < 2) return false;
  std::string first = argv[1];
  return first == "render" || first == "rotation" || first == "info" || first == "generate";
}

}  // namespace qv
