#include "app/rotation_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include <glm/gtc/constants.hpp>
#include <glm/matrix.hpp>

#include "app/rotation_report.h"
#include "json/json_writer.h"
#include "math/axis_angle.h"
#include "math/euler.h"
#include "math/interpolation.h"
#include "math/quaternion.h"
#include "math/rotation_about_line.h"
#include "math/rotation_matrix.h"
#include "math/rotation_spec.h"

namespace qv {

const char* rotation_usage() {
  return R"(usage: quatview rotation COMMAND ... [--json]

  convert SPEC                   every representation of one rotation
  compose SPEC SPEC...           the product; the first SPEC is applied first (R = Rn ... R2 R1)
  apply SPEC x,y,z               the rotated vector R v
  interpolate FROM TO --method euler:SEQ|matrix|nlerp|slerp [--steps N]
                                 N + 1 samples at t = 0, 1/N, ..., 1 (N defaults to 10), with the angle
                                 travelled and the angular speed
  about-axis --axis x,y,z --angle DEG [--point x,y,z]
                                 the 4x4 rotation about the line through the point (default the origin),
                                 by the 7-step composite, Rodrigues and the quaternion form

SPEC (degrees at the edges, radians only in rotvec):
  quat:w,x,y,z                   normalised; scalar first
  axis:x,y,z:DEG                 right-handed
  rotvec:x,y,z                   axis * angle in radians
  euler:SEQ:a,b,c                SEQ: three of X,Y,Z (neighbours differ); uppercase intrinsic (about the
                                 turned axes, R = R1 R2 R3), lowercase extrinsic (about fixed axes,
                                 R = R3 R2 R1); angles in degrees, in letter order
  matrix:r00,r01,...,r22         row-major, acting on column vectors; must be a rotation within 1e-6
  basis:u1,u2,u3;v1,v2,v3;w1,w2,w3   the images of x, y, z (the matrix's columns)

--json prints one JSON object. Exit status: 0 ok, 2 bad input (one line on stderr).
See docs/rotation.md.
)";
}

namespace {

constexpr double kDegToRad = glm::pi<double>() / 180.0;
constexpr double kRadToDeg = 180.0 / glm::pi<double>();

// Raised for bad input; caught in run_rotation_command and printed as one line.
struct UsageError {
  std::string message;
};

[[noreturn]] void bad(const std::string& message) { throw UsageError{message}; }

// The arguments after the subcommand, split into positionals and --name value / --name=value options.
struct Arguments {
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool json = false;
};

Arguments split(const std::vector<std::string>& args, const std::vector<std::string>& value_options) {
  Arguments out;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--json") {
      out.json = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) {
      out.positional.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2), value;
    size_t eq = name.find('=');
    bool has_value = eq != std::string::npos;
    if (has_value) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (std::find(value_options.begin(), value_options.end(), name) == value_options.end()) {
      bad("unknown option --" + name + " for '" + args[0] + "'");
    }
    if (!has_value) {
      if (i + 1 >= args.size()) bad("option --" + name + " needs a value");
      value = args[++i];
    }
    if (out.options.count(name)) bad("option --" + name + " given twice");
    out.options[name] = value;
  }
  return out;
}

glm::dquat spec_or_throw(const std::string& text) {
  RotationSpecResult result = parse_rotation_spec(text);
  if (!result.rotation) bad(result.error);
  return *result.rotation;
}

glm::dvec3 vector_or_throw(const std::string& text, const std::string& what) {
  std::string error;
  auto values = parse_number_list(text, 3, error);
  if (!values) bad(what + " \"" + text + "\": " + error);
  return glm::dvec3((*values)[0], (*values)[1], (*values)[2]);
}

void require_positionals(const Arguments& a, size_t count, const std::string& command, const char* form) {
  if (a.positional.size() != count) {
    bad("'" + command + "' takes " + form + ", got " + std::to_string(a.positional.size()) + " argument" +
        (a.positional.size() == 1 ? "" : "s"));
  }
}

bool all_finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

void json_matrix4(JsonWriter& json, const glm::dmat4& m) {
  json.begin_array();
  for (int row = 0; row < 4; ++row) {
    double values[4] = {m[0][row], m[1][row], m[2][row], m[3][row]};
    json.numbers(values, 4);
  }
  json.end_array();
}

void table_matrix(std::ostream& out, const char* label, const glm::dmat4& m) {
  for (int row = 0; row < 4; ++row) {
    out << (row == 0 ? label : "") << std::string(row == 0 ? 0 : std::string(label).size(), ' ');
    for (int c = 0; c < 4; ++c) out << (c ? "  " : "") << format_double(m[c][row]);
    out << "\n";
  }
}

double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) {
  double d = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  }
  return d;
}

// --- Subcommands ---

int convert(const std::vector<std::string>& args, std::ostream& out) {
  Arguments a = split(args, {});
  require_positionals(a, 1, "convert", "one SPEC");
  glm::dquat q = spec_or_throw(a.positional[0]);
  if (a.json) {
    JsonWriter json;
    json.begin_object();
    json.key("input").value(a.positional[0]);
    write_rotation_report(json, q);
    json.end_object();
    out << json.str();
  } else {
    out << "input        " << a.positional[0] << "\n";
    write_rotation_table(out, q);
  }
  return 0;
}

int compose(const std::vector<std::string>& args, std::ostream& out) {
  Arguments a = split(args, {});
  if (a.positional.size() < 2) bad("'compose' takes two or more SPECs");
  glm::dquat product(1.0, 0.0, 0.0, 0.0);
  for (const std::string& spec : a.positional) product = spec_or_throw(spec) * product;
  product = normalize_or_identity(product);  // n products drift by n ulps; renormalise once
  const char* order = "the first SPEC is applied first: R = Rn ... R2 R1";
  if (a.json) {
    JsonWriter json;
    json.begin_object();
    json.key("inputs").begin_array();
    for (const std::string& spec : a.positional) json.value(spec);
    json.end_array();
    json.key("order").value(order);
    write_rotation_report(json, product);
    json.end_object();
    out << json.str();
  } else {
    out << "order        " << order << "\n";
    for (size_t i = 0; i < a.positional.size(); ++i) {
      out << "R" << i + 1 << std::string(i + 1 < 10 ? 11 : 10, ' ') << a.positional[i] << "\n";
    }
    write_rotation_table(out, product);
  }
  return 0;
}

int apply(const std::vector<std::string>& args, std::ostream& out) {
  Arguments a = split(args, {});
  require_positionals(a, 2, "apply", "SPEC and x,y,z");
  glm::dquat q = normalize_or_identity(spec_or_throw(a.positional[0]));
  glm::dvec3 v = vector_or_throw(a.positional[1], "vector");
  glm::dvec3 rotated = quat_to_matrix(q) * v;
  if (!all_finite({rotated.x, rotated.y, rotated.z})) bad("the rotated vector overflows a double");
  if (a.json) {
    JsonWriter json;
    json.begin_object();
    json.key("input").value(a.positional[0]);
    json.key("vector").numbers(&v[0], 3);
    json.key("rotated").numbers(&rotated[0], 3);
    write_rotation_report(json, q);
    json.end_object();
    out << json.str();
  } else {
    out << "vector       " << format_double(v.x) << "  " << format_double(v.y) << "  " << format_double(v.z) << "\n";
    out << "rotated      " << format_double(rotated.x) << "  " << format_double(rotated.y) << "  "
        << format_double(rotated.z) << "   (R v)\n";
  }
  return 0;
}

int interpolate(const std::vector<std::string>& args, std::ostream& out) {
  Arguments a = split(args, {"method", "steps"});
  require_positionals(a, 2, "interpolate", "FROM and TO");
  glm::dquat from = normalize_or_identity(spec_or_throw(a.positional[0]));
  glm::dquat to = normalize_or_identity(spec_or_throw(a.positional[1]));
  if (!a.options.count("method")) bad("'interpolate' needs --method euler:SEQ|matrix|nlerp|slerp");
  std::string method = a.options["method"];
  int steps = 10;
  if (a.options.count("steps")) {
    const std::string& text = a.options["steps"];
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), steps);
    if (ec != std::errc() || end != text.data() + text.size() || steps < 1 || steps > 10000) {
      bad("--steps \"" + text + "\": expected a whole number from 1 to 10000");
    }
  }

  std::optional<EulerConvention> convention;
  std::function<std::optional<glm::dquat>(double)> curve;
  if (method.rfind("euler:", 0) == 0) {
    convention = parse_euler_convention(method.substr(6));
    if (!convention) {
      bad("--method \"" + method + "\": unknown Euler sequence (three of X, Y, Z, neighbours different)");
    }
    curve = [&](double t) { return std::optional<glm::dquat>(euler_lerp(from, to, *convention, t)); };
  } else if (method == "matrix") {
    curve = [&](double t) { return matrix_lerp_projected(from, to, t); };
  } else if (method == "nlerp") {
    curve = [&](double t) { return std::optional<glm::dquat>(nlerp(from, to, t)); };
  } else if (method == "slerp") {
    curve = [&](double t) { return std::optional<glm::dquat>(slerp(from, to, t)); };
  } else {
    bad("--method \"" + method + "\": expected euler:SEQ, matrix, nlerp or slerp");
  }

  const double h = 1e-6;
  struct Sample {
    double t;
    std::optional<glm::dquat> q;
    double angle_from_start_deg = 0.0;
    std::optional<double> speed_deg;
    glm::dmat3 raw;
    RotationCheck raw_check;
  };
  std::vector<Sample> samples;
  for (int i = 0; i <= steps; ++i) {
    Sample s;
    s.t = static_cast<double>(i) / steps;
    s.q = curve(s.t);
    if (s.q) {
      *s.q = canonical(*s.q);
      s.angle_from_start_deg = angle_between(from, *s.q) * kRadToDeg;
      double lo = std::max(0.0, s.t - h), hi = std::min(1.0, s.t + h);
      auto q_lo = curve(lo), q_hi = curve(hi);
      if (q_lo && q_hi) s.speed_deg = angle_between(*q_lo, *q_hi) / (hi - lo) * kRadToDeg;
    }
    if (method == "matrix") {
      s.raw = matrix_lerp_raw(quat_to_matrix(from), quat_to_matrix(to), s.t);
      s.raw_check = check_rotation(s.raw);
    }
    samples.push_back(s);
  }
  double total_deg = angle_between(from, to) * kRadToDeg;
  const char* speed_note = "angular_speed_deg is degrees per unit t; slerp's equals angle_deg at every t";

  if (a.json) {
    JsonWriter json;
    json.begin_object();
    json.key("from").value(a.positional[0]);
    json.key("to").value(a.positional[1]);
    json.key("method").value(method);
    json.key("steps").value(steps);
    json.key("angle_deg").value(total_deg);
    json.key("note").value(speed_note);
    json.key("samples").begin_array();
    for (const Sample& s : samples) {
      json.begin_object();
      json.key("t").value(s.t);
      if (s.q) {
        double quat[4] = {s.q->w, s.q->x, s.q->y, s.q->z};
        json.key("quat_wxyz").numbers(quat, 4);
        json.key("angle_from_start_deg").value(s.angle_from_start_deg);
      } else {
        json.key("quat_wxyz").null();
        json.key("note").value("the lerped matrix is singular: no nearest rotation");
      }
      if (s.speed_deg) {
        json.key("angular_speed_deg").value(*s.speed_deg);
      } else {
        json.key("angular_speed_deg").null();
      }
      if (convention && s.q) {
        glm::dvec3 e = quat_to_euler(from, *convention).angles_rad +
                       s.t * (quat_to_euler(to, *convention).angles_rad - quat_to_euler(from, *convention).angles_rad);
        e *= kRadToDeg;
        json.key("euler_deg").numbers(&e[0], 3);
      }
      if (method == "matrix") {
        json.key("raw_matrix").begin_array();
        for (int row = 0; row < 3; ++row) {
          double values[3] = {s.raw[0][row], s.raw[1][row], s.raw[2][row]};
          json.numbers(values, 3);
        }
        json.end_array();
        json.key("raw_det").value(s.raw_check.det);
        json.key("raw_orthogonality_error").value(s.raw_check.frobenius_error);
      }
      json.end_object();
    }
    json.end_array();
    json.end_object();
    out << json.str();
  } else {
    out << "method       " << method << "   (" << format_double(total_deg) << " degrees from FROM to TO)\n";
    out << "t  quat_wxyz  angle_from_start_deg  angular_speed_deg";
    if (method == "matrix") out << "  raw_det  raw_orthogonality_error";
    out << "\n";
    for (const Sample& s : samples) {
      out << format_double(s.t) << "  ";
      if (s.q) {
        out << format_double(s.q->w) << "," << format_double(s.q->x) << "," << format_double(s.q->y) << ","
            << format_double(s.q->z) << "  " << format_double(s.angle_from_start_deg);
      } else {
        out << "(singular: no nearest rotation)  -";
      }
      out << "  " << (s.speed_deg ? format_double(*s.speed_deg) : std::string("-"));
      if (method == "matrix") {
        out << "  " << format_double(s.raw_check.det) << "  " << format_double(s.raw_check.frobenius_error);
      }
      out << "\n";
    }
    out << "(" << speed_note << ")\n";
  }
  return 0;
}

int about_axis(const std::vector<std::string>& args, std::ostream& out) {
  Arguments a = split(args, {"point", "axis", "angle"});
  require_positionals(a, 0, "about-axis", "only options");
  if (!a.options.count("axis") || !a.options.count("angle")) {
    bad("'about-axis' needs --axis x,y,z and --angle DEG (and optionally --point x,y,z)");
  }
  glm::dvec3 point = a.options.count("point") ? vector_or_throw(a.options["point"], "--point") : glm::dvec3(0.0);
  glm::dvec3 axis = vector_or_throw(a.options["axis"], "--axis");
  std::optional<double> angle_deg = parse_number(a.options["angle"]);
  if (!angle_deg) bad("--angle \"" + a.options["angle"] + "\": not a finite number of degrees");
  double length = glm::length(axis);
  if (!(length > 0.0) || !std::isfinite(length)) bad("--axis \"" + a.options["axis"] + "\": zero (or overflowing) length");
  glm::dvec3 unit = axis / length;
  double angle_rad = *angle_deg * kDegToRad;

  LineRotationSteps steps = rotation_about_line_steps(point, unit, angle_rad);
  glm::dmat4 composite = rotation_about_line_composite(point, unit, angle_rad);
  glm::dmat4 quaternion = rotation_about_line_quaternion(point, unit, angle_rad);
  glm::dmat4 rodrigues = rotation_about_line_rodrigues(point, unit, angle_rad);
  double diff = std::max(max_abs_diff(composite, quaternion), max_abs_diff(composite, rodrigues));
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(composite[c][r])) bad("--point is too large: the matrix overflows a double");
    }
  }

  if (a.json) {
    JsonWriter json;
    json.begin_object();
    json.key("point").numbers(&point[0], 3);
    json.key("axis").numbers(&unit[0], 3);
    json.key("angle_deg").value(*angle_deg);
    json.key("alpha_deg").value(steps.alpha_rad * kRadToDeg);
    json.key("beta_deg").value(steps.beta_rad * kRadToDeg);
    json.key("matrix");
    json_matrix4(json, composite);
    json.key("composite").begin_object();
    json.key("formula").value("T2 Rz(alpha) Ry(-beta) Rx(theta) Ry(beta) Rz(-alpha) T1");
    json.key("steps").begin_array();
    for (int i = 0; i < 7; ++i) {
      json.begin_object();
      json.key("name").value(steps.names[i]);
      json.key("matrix");
      json_matrix4(json, steps.steps[i]);
      json.end_object();
    }
    json.end_array();
    json.key("matrix");
    json_matrix4(json, composite);
    json.end_object();
    json.key("quaternion").begin_object();
    json.key("formula").value("v -> p + q (v - p) q*");
    glm::dquat q = canonical(axis_angle_to_quat(unit, angle_rad));
    double quat[4] = {q.w, q.x, q.y, q.z};
    json.key("quat_wxyz").numbers(quat, 4);
    json.key("matrix");
    json_matrix4(json, quaternion);
    json.end_object();
    json.key("rodrigues").begin_object();
    json.key("formula").value("T(p) (I + sin(theta) K + (1 - cos(theta)) K^2) T(-p)");
    json.key("matrix");
    json_matrix4(json, rodrigues);
    json.end_object();
    json.key("max_difference").value(diff);
    json.end_object();
    out << json.str();
  } else {
    out << "line         through " << format_double(point.x) << "," << format_double(point.y) << ","
        << format_double(point.z) << " along " << format_double(unit.x) << "," << format_double(unit.y) << ","
        << format_double(unit.z) << ", angle " << format_double(*angle_deg) << " degrees\n";
    out << "alpha_deg    " << format_double(steps.alpha_rad * kRadToDeg) << "   (azimuth of the axis)\n";
    out << "beta_deg     " << format_double(steps.beta_rad * kRadToDeg) << "   (elevation of the axis)\n";
    table_matrix(out, "composite    ", composite);
    out << "             T2 Rz(alpha) Ry(-beta) Rx(theta) Ry(beta) Rz(-alpha) T1\n";
    table_matrix(out, "quaternion   ", quaternion);
    out << "             v -> p + q (v - p) q*\n";
    out << "max_difference " << format_double(diff) << "   (composite vs quaternion and Rodrigues)\n";
  }
  return 0;
}

}  // namespace

int run_rotation_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << rotation_usage();
    return 2;
  }
  if (std::find(args.begin(), args.end(), "--help") != args.end() ||
      std::find(args.begin(), args.end(), "-h") != args.end()) {
    out << rotation_usage();
    return 0;
  }
  const std::string& command = args[0];
  try {
    if (command == "convert") return convert(args, out);
    if (command == "compose") return compose(args, out);
    if (command == "apply") return apply(args, out);
    if (command == "interpolate") return interpolate(args, out);
    if (command == "about-axis") return about_axis(args, out);
    bad("unknown command '" + command + "' (convert, compose, apply, interpolate, about-axis; see --help)");
  } catch (const UsageError& e) {
    err << "quatview rotation: " << e.message << "\n";
    return 2;
  }
}

}  // namespace qv
