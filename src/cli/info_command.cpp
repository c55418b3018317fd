#include "cli/info_command.h"

#include <cstdio>
#include <iostream>

#include <sys/stat.h>
#include <unistd.h>

#include "cli/arg_parse.h"
#include "gltf/extension_support.h"
#include "gltf/load_model.h"
#include "json/json_writer.h"
#include "mesh/mesh_lod.h"
#include "platform/huge_page_restart.h"
#include "text/printable.h"

namespace qv {
namespace {

constexpr const char* kUsage = "usage: quatview info MODEL [--json] [--levels]";
constexpr const char* kOptions =
    "  --json       the same as one JSON object\n"
    "  --levels     also build the simplified levels the window draws while the model turns and report them\n"
    "               on the interaction line (seconds for a million triangles; without it the load alone,\n"
    "               about as fast as reading the file)\n"
    "  --no-levels  the default: do not build them (the interaction line says so)";
constexpr const char* kNoLevelsNote = "not built (quatview info --levels builds them)";
constexpr const char* kExitStatus =
    "exit status: 0 the model loads, 2 bad arguments or a model that does not load (one line on stderr),\n"
    "3 standard output could not be written";
constexpr long long kProgressFileBytes = 16ll << 20;

std::string vec3_text(const glm::vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g)", v.x, v.y, v.z);
  return text;
}

// Every string in the text report came from the file or the command line: escaped, so an ESC or a CR in
// a generator, a camera's name or an extension's cannot rewrite the terminal or fake a line.
std::string list_text(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + printable(name);
  return text;
}

void write_vec3(JsonWriter& json, const char* key, const glm::vec3& v) {
  const double values[3] = {v.x, v.y, v.z};
  json.key(key).numbers(values, 3);
}

void write_strings(JsonWriter& json, const char* key, const std::vector<std::string>& values) {
  json.key(key).begin_array();
  for (const std::string& value : values) json.value(value);
  json.end_array();
}

bool is_required(const ModelSummary& s, const std::string& name) {
  for (const std::string& required : s.extensions_required) {
    if (required == name) return true;
  }
  return false;
}

void print_json(const std::string& path, const LoadedModel& result, const LodSet& lod, std::ostream& out) {
  const ModelSummary& s = result.summary;
  const Bounds& bounds = result.mesh.bounds;
  JsonWriter json;
  json.begin_object();
  json.key("model").value(path);
  json.key("container").value(s.container);
  json.key("generator").value(s.generator);
  json.key("scenes").value(s.scene_count);
  json.key("drawn_scene").value(s.drawn_scene);
  json.key("nodes").value(s.node_count);
  json.key("meshes").value(s.mesh_count);
  json.key("primitives").value(s.primitive_count);
  json.key("drawn_primitives").value(s.drawn_primitive_count);
  json.key("vertices").value(static_cast<unsigned long long>(s.vertex_count));
  json.key("triangles").value(static_cast<unsigned long long>(s.triangle_count));
  json.key("lines").value(static_cast<unsigned long long>(s.line_count));
  json.key("points").value(static_cast<unsigned long long>(s.point_count));
  json.key("interaction").begin_object();
  json.key("lod_triangles").begin_array();
  for (const LodLevel& level : lod.levels) json.value(static_cast<unsigned long long>(level.triangle_count()));
  json.end_array();
  json.key("lod_errors").begin_array();
  for (const LodLevel& level : lod.levels) json.value_float(level.error);
  json.end_array();
  json.key("note").value(lod.note);
  json.end_object();
  json.key("bounds").begin_object();
  write_vec3(json, "min", bounds.min);
  write_vec3(json, "max", bounds.max);
  write_vec3(json, "center", bounds.center);
  json.key("radius").value_float(bounds.radius);
  json.end_object();
  json.key("materials").value(s.material_count);
  json.key("textures").value(s.texture_count);
  json.key("images").value(s.image_count);
  json.key("decoded_textures").value(s.decoded_texture_count);
  json.key("cameras").begin_array();
  for (const CameraSummary& camera : s.cameras) {
    json.begin_object();
    json.key("name").value(camera.name);
    json.key("type").value(camera.type);
    if (camera.type == "perspective") {
      json.key("yfov_deg").value(camera.yfov_deg);
      json.key("aspect_ratio").value(camera.aspect_ratio);
    } else {
      json.key("xmag").value(camera.xmag);
      json.key("ymag").value(camera.ymag);
    }
    json.key("znear").value(camera.znear);
    json.key("zfar").value(camera.zfar);
    json.key("placed").value(camera.placed);
    if (camera.placed) {
      json.key("node").value(camera.node);
      const double position[3] = {camera.position.x, camera.position.y, camera.position.z};
      json.key("position").numbers(position, 3);
    }
    json.end_object();
  }
  json.end_array();
  write_strings(json, "extensions_used", s.extensions_used);
  write_strings(json, "extensions_required", s.extensions_required);
  json.key("extensions").begin_array();
  for (const std::string& name : s.extensions_used) {
    json.begin_object();
    json.key("name").value(name);
    json.key("required").value(is_required(s, name));
    json.key("supported").value(extension_is_supported(name));
    json.end_object();
  }
  json.end_array();
  write_strings(json, "warnings", result.warnings);
  json.end_object();
  out << json.str() << "\n";
}

void print_text(const std::string& path, const LoadedModel& result, const LodSet& lod, std::ostream& out) {
  const ModelSummary& s = result.summary;
  const Bounds& bounds = result.mesh.bounds;
  out << "model:        " << printable(path, kPrintablePathBytes) << " (" << s.container
      << (s.generator.empty() ? "" : ", " + printable(s.generator)) << ")\n";
  out << "scenes:       " << s.scene_count;
  if (s.drawn_scene >= 0) out << " (drawing scene " << s.drawn_scene << ")";
  out << "\n";
  out << "nodes:        " << s.node_count << "\n";
  out << "meshes:       " << s.mesh_count << "\n";
  out << "primitives:   " << s.primitive_count << " (" << s.drawn_primitive_count << " drawn, after instancing)\n";
  out << "vertices:     " << s.vertex_count << "\n";
  out << "triangles:    " << s.triangle_count << "\n";
  if (s.line_count) out << "lines:        " << s.line_count << "\n";
  if (s.point_count) out << "points:       " << s.point_count << "\n";
  out << "interaction:  " << lod.note << "\n";
  out << "bounds:       min " << vec3_text(bounds.min) << " max " << vec3_text(bounds.max) << "\n";
  out << "sphere:       centre " << vec3_text(bounds.center) << " radius " << bounds.radius << "\n";
  out << "materials:    " << s.material_count << "\n";
  out << "textures:     " << s.texture_count << " (" << s.decoded_texture_count << " decoded)\n";
  out << "cameras:      " << s.cameras.size() << "\n";
  for (const CameraSummary& camera : s.cameras) {
    out << "  " << (camera.name.empty() ? "(unnamed)" : printable(camera.name)) << ": " << printable(camera.type);
    if (camera.type == "perspective") out << ", yfov " << camera.yfov_deg << " deg";
    out << ", znear " << camera.znear << ", zfar " << camera.zfar;
    if (camera.placed) {
      out << ", at " << vec3_text(glm::vec3(camera.position)) << " (node " << camera.node << ")";
    } else {
      out << ", not in the drawn scene";
    }
    out << "\n";
  }
  out << "extensions used:     " << (s.extensions_used.empty() ? "none" : "") << "\n";
  for (const std::string& name : s.extensions_used) {
    out << "  " << printable(name) << ": " << (extension_is_supported(name) ? "read" : "ignored")
        << (is_required(s, name) ? ", required" : "") << "\n";
  }
  out << "extensions required: " << list_text(s.extensions_required) << "\n";
  out << "warnings:     " << result.warnings.size() << "\n";
  for (const std::string& warning : result.warnings) out << "  " << printable(warning, 1024) << "\n";
}

}  // namespace

int run_info_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  static const ArgumentSpec spec{{{"--json", "", 0, "", ""},
                                  {"--levels", "", 0, "", ""},
                                  {"--no-levels", "", 0, "", ""},
                                  {"--help", "-h", 0, "", ""}}};
  const Expected<ParsedArguments> parsed = parse_arguments(args, spec);
  if (!parsed) {
    err << "quatview info: " << parsed.error().message << "\n" << kUsage << "\n";
    return 2;
  }
  if (parsed->has("--help")) {
    out << kUsage << "\n" << kOptions << "\n" << kExitStatus << "\n";
    return 0;
  }
  if (parsed->positional.size() > 1) {
    err << "quatview info: one model at a time\n" << kUsage << "\n";
    return 2;
  }
  if (parsed->positional.empty()) {
    err << kUsage << "\n";
    return 2;
  }
  if (parsed->has("--levels") && parsed->has("--no-levels")) {
    err << "quatview info: --levels and --no-levels contradict each other\n" << kUsage << "\n";
    return 2;
  }
  // Arguments are valid and a load is about to allocate: restart once with huge pages (see the header).
  std::vector<std::string> command_args{"info"};
  command_args.insert(command_args.end(), args.begin(), args.end());
  restart_with_huge_pages(command_args);

  const std::string& path = parsed->positional[0];
  const bool as_json = parsed->has("--json");
  LoadOptions options;
  struct stat info {};
  const bool big = ::stat(path.c_str(), &info) == 0 && info.st_size >= kProgressFileBytes;
  const bool show_progress = big && &err == &std::cerr && ::isatty(STDERR_FILENO);
  int last_percent = -1;
  if (show_progress) {
    options.progress = [&](float fraction) {
      const int percent = static_cast<int>(fraction * 100.0f);
      if (percent == last_percent) return;
      last_percent = percent;
      err << "\rloading " << printable(path) << ": " << percent << "%" << std::flush;
    };
  }
  const Expected<LoadedModel> result = load_model(path, options);
  if (show_progress) err << "\r\033[K" << std::flush;  // clear the progress line
  if (!result) {
    err << "quatview info: " << printable(result.error().message, 1024) << "\n";
    return 2;
  }
  const LodSet lod = parsed->has("--levels") ? build_lod_levels(result->mesh) : LodSet{{}, kNoLevelsNote};
  if (as_json) {
    print_json(path, *result, lod, out);
  } else {
    print_text(path, *result, lod, out);
  }
  return 0;
}

}  // namespace qv
