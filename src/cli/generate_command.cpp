#include "cli/generate_command.h"

#include <cctype>
#include <cstdint>
#include <optional>

#include "cli/arg_parse.h"
#include "fileio/atomic_file.h"
#include "gltf/write_glb.h"
#include "mesh/mesh_data.h"
#include "mesh/shapes.h"
#include "text/printable.h"

namespace qv {
namespace {

constexpr const char* kUsage =
    "usage: quatview generate aircraft -o FILE.glb\n"
    "       quatview generate sphere --triangles N -o FILE.glb\n"
    "\n"
    "Writes a procedural model as binary glTF.\n"
    "  aircraft           the bundled default model (+Y up, nose towards +Z; see assets/README.md)\n"
    "  sphere             a unit UV sphere with at least N triangles (1 to 5000000), for benchmarks\n"
    "  -o, --output FILE  the .glb to write (replaced atomically if it exists; a directory, device or\n"
    "                     FIFO is refused)\n"
    "  --triangles N      sphere only: the minimum triangle count\n"
    "  -h, --help         this text\n"
    "\n"
    "exit status: 0 written, 2 bad arguments, 3 the file (or standard output) could not be written\n";

int bad_arguments(std::ostream& err, const std::string& message) {
  err << "quatview generate: " << printable(message, 1024) << " (see 'quatview generate --help')\n";
  return 2;
}

// Digits only: "1e6", "-5", "10k" and "" are refused rather than half-read.
std::optional<std::size_t> parse_count(const std::string& text) {
  if (text.empty() || text.size() > 12) return std::nullopt;
  std::size_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + static_cast<std::size_t>(c - '0');
  }
  return value;
}

bool ends_with_glb(const std::string& path) {
  if (path.size() < 4) return false;
  std::string suffix = path.substr(path.size() - 4);
  for (char& c : suffix) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return suffix == ".glb";
}

}  // namespace

int run_generate_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  static const ArgumentSpec spec{
      {{"--output", "-o", 1, "FILE", ""}, {"--triangles", "", 1, "N", ""}, {"--help", "-h", 0, "", ""}},
      /*single_dash_options=*/true,
      /*last_wins=*/true};
  const Expected<ParsedArguments> parsed = parse_arguments(args, spec);
  if (!parsed) return bad_arguments(err, parsed.error().message);
  const ParsedArguments& given = *parsed;
  if (given.has("--help")) {
    out << kUsage;
    return 0;
  }
  if (given.positional.size() > 1)
    return bad_arguments(err, "unexpected argument " + quoted_printable(given.positional[1]));
  const std::string shape = given.positional.empty() ? "" : given.positional[0];
  const std::string output = given.value_or("--output", "");
  std::optional<std::size_t> triangles;
  if (const std::string* value = given.value("--triangles")) {
    triangles = parse_count(*value);
    if (!triangles || *triangles < 1 || *triangles > kMaxGenerateTriangles) {
      return bad_arguments(err, "--triangles must be a whole number from 1 to " +
                                    std::to_string(kMaxGenerateTriangles) + ", not " + quoted_printable(*value));
    }
  }
  if (shape.empty()) return bad_arguments(err, "which model? 'aircraft' or 'sphere'");
  if (shape != "aircraft" && shape != "sphere") {
    return bad_arguments(err, "unknown model " + quoted_printable(shape) + "; expected 'aircraft' or 'sphere'");
  }
  if (shape == "aircraft" && triangles) return bad_arguments(err, "--triangles applies only to 'sphere'");
  if (shape == "sphere" && !triangles) return bad_arguments(err, "'sphere' needs --triangles N");
  if (output.empty()) return bad_arguments(err, "no output file; give -o FILE.glb");
  if (!ends_with_glb(output)) return bad_arguments(err, "the output " + quoted_printable(output) + " must end in .glb");

  // Checked before the mesh is made: a refused output costs no time. The atomic write checks again.
  if (Expected<std::string> target = check_output_path(output); !target) {
    err << "quatview generate: " << printable(target.error().message, 1024) << "\n";
    return 3;
  }
  const MeshData mesh = shape == "aircraft" ? make_aircraft() : make_uv_sphere(*triangles);
  const Expected<std::string> encoded = encode_glb(mesh);
  if (!encoded) {
    err << "quatview generate: " << printable(encoded.error().message, 1024) << "\n";
    return 2;
  }
  const std::string& bytes = *encoded;
  if (Expected<void> written = write_file_atomically(output, bytes, ".glb"); !written) {
    err << "quatview generate: " << printable(written.error().message, 1024) << "\n";
    return 3;
  }
  out << "wrote " << printable(output, kPrintablePathBytes) << ": " << shape << ", " << mesh.triangle_count()
      << " triangles, " << mesh.positions.size() << " vertices, " << mesh.materials.size() << " materials, "
      << bytes.size() << " bytes\n";
  return 0;
}

}  // namespace qv
