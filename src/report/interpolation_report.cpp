#include "report/interpolation_report.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "report/matrix_print.h"
#include "report/text_number.h"

namespace qv {

namespace {

constexpr double kRadToDeg = 180.0 / glm::pi<double>();

const char* kSpeedNote = "angular_speed_deg is degrees per unit t; slerp's equals the degrees turned at every t";
const char* kSignNote =
    "quat_wxyz keeps its sign along the path (no sign is chosen per sample): q and -q are the same rotation";
const char* kThetaNote =
    "theta = acos(cos theta) is the angle between q1 and q2 on the unit sphere of quaternions: half the rotation "
    "angle between them";

const char* arc_taken(const SlerpPlan& arc) { return arc.long_way ? "long way" : "shortest"; }

std::string arc_sentence(const PathRequest& request, const SlerpPlan& arc) {
  const std::string dot = format_text_number(arc.dot), turn = format_text_number(2.0 * arc.theta_rad * kRadToDeg);
  if (arc.long_way) {
    return "long way (--long-way): the literal arc to TO, as q1 . q2 = " + dot + " < 0; it turns " + turn + " degrees";
  }
  if (arc.negated) {
    return "shortest: q1 . q2 = " + dot + " < 0, so it runs to -TO, the same rotation as TO; it turns " + turn +
           " degrees";
  }
  return std::string("shortest (q1 . q2 = ") + dot +
         " >= 0: " + (request.arc == SlerpArc::literal ? "the literal arc is the short one" : "no sign to flip") +
         "); it turns " + turn + " degrees";
}

bool explains(const PathRequest& request) {
  return request.method == PathMethod::slerp || request.method == PathMethod::nlerp;
}

}  // namespace

void write_interpolation(JsonWriter& json, const PathRequest& request, const InterpolationPath& path,
                         const InterpolationLabels& labels) {
  const bool euler = request.method == PathMethod::euler, matrix = request.method == PathMethod::matrix;
  json.key("from").value(labels.from);
  json.key("to").value(labels.to);
  json.key("method").value(labels.method);
  if (euler) {
    json.key("convention").value(request.convention->name());
    json.key("euler_source").value(path.euler_typed ? "typed" : "extracted");
  }
  if (!labels.controls.empty()) {
    json.key("controls").begin_array();
    for (const std::string& spec : labels.controls) json.value(spec);
    json.end_array();
  }
  json.key("steps").value(request.steps);
  json.key("angle_deg").value(path.angle_rad * kRadToDeg);
  if (request.method == PathMethod::slerp) {
    json.key("arc").begin_object();
    json.key("requested").value(request.arc == SlerpArc::literal ? "long way" : "shortest");
    json.key("taken").value(arc_taken(path.arc));
    json.key("negated_to").value(path.arc.negated);
    json.key("turn_deg").value(2.0 * path.arc.theta_rad * kRadToDeg);
    json.end_object();
  }
  json.key("note").value(kSpeedNote);
  json.key("sign_note").value(kSignNote);
  json.key("samples").begin_array();
  for (size_t n = 0; n < path.samples.size(); ++n) {
    const OrientationSample& s = path.samples[n];
    const PathSampleDetail& d = path.details[n];
    json.begin_object();
    json.key("t").value(s.t);
    if (s.q) {
      double quat[4] = {s.q->w, s.q->x, s.q->y, s.q->z};
      json.key("quat_wxyz").numbers(quat, 4);
      json.key("angle_from_start_deg").value(s.angle_from_start_rad * kRadToDeg);
    } else {
      json.key("quat_wxyz").null();
      json.key("note").value("the lerped matrix is singular: no nearest rotation");
    }
    if (s.speed_rad) {
      json.key("angular_speed_deg").value(*s.speed_rad * kRadToDeg);
    } else {
      json.key("angular_speed_deg").null();
    }
    if (euler) {
      json.key("euler_deg").numbers(&d.euler_deg[0], 3);
      json.key("gimbal_margin_deg").value(d.gimbal_margin_deg);
    }
    if (matrix) {
      json.key("raw_matrix");
      json_matrix(json, d.raw_matrix);
      json.key("raw_det").value(d.raw_check.det);
      json.key("raw_orthogonality_error").value(d.raw_check.frobenius_error);
    }
    json.end_object();
  }
  json.end_array();
  if (labels.explain && explains(request)) {
    json.key("explain").begin_object();
    json.key("dot").value(path.dot);
    json.key("cos_theta").value(std::cos(path.arc.theta_rad));
    json.key("theta_deg").value(path.arc.theta_rad * kRadToDeg);
    json.key("rotation_angle_deg").value(2.0 * path.arc.theta_rad * kRadToDeg);
    json.key("theta_note").value(kThetaNote);
    double to[4] = {path.arc.to.w, path.arc.to.x, path.arc.to.y, path.arc.to.z};
    json.key("arc_end").numbers(to, 4);
    json.key("samples").begin_array();
    for (size_t n = 0; n < path.samples.size(); ++n) {
      const PathSampleDetail& d = path.details[n];
      json.begin_object();
      json.key("t").value(path.samples[n].t);
      if (request.method == PathMethod::slerp) {
        double weights[2] = {d.slerp_weights.from, d.slerp_weights.to};
        json.key("slerp_weights").numbers(weights, 2);
      } else {
        json.key("lerp_length").value(d.lerp_length);
      }
      json.end_object();
    }
    json.end_array();
    json.end_object();
  }
}

void print_interpolation(std::ostream& out, const PathRequest& request, const InterpolationPath& path,
                         const InterpolationLabels& labels) {
  const bool matrix = request.method == PathMethod::matrix;
  out << "method       " << labels.method << "   (" << format_text_number(path.angle_rad * kRadToDeg)
      << " degrees from FROM to TO)\n";
  if (request.method == PathMethod::slerp) out << "arc          " << arc_sentence(request, path.arc) << "\n";
  if (request.method == PathMethod::euler) {
    out << "euler        " << request.convention->name() << " angles lerped "
        << (path.euler_typed ? "as typed" : "as extracted (an end is not a triple typed in this convention)") << ": "
        << spec_vector(path.euler_from_deg) << " -> " << spec_vector(path.euler_to_deg) << " degrees\n";
  }
  if (!labels.controls.empty()) {
    out << "controls     " << labels.controls[0] << "  " << labels.controls[1]
        << "   (De Casteljau with slerp: FROM, B, C, TO)\n";
  }
  out << "t  quat_wxyz  angle_from_start_deg  angular_speed_deg";
  if (matrix) out << "  raw_det  raw_orthogonality_error";
  out << "\n";
  for (size_t n = 0; n < path.samples.size(); ++n) {
    const OrientationSample& s = path.samples[n];
    out << format_text_number(s.t) << "  ";
    if (s.q) {
      out << text_quat(*s.q, ",") << "  " << format_text_number(s.angle_from_start_rad * kRadToDeg);
    } else {
      out << "(singular: no nearest rotation)  -";
    }
    out << "  " << (s.speed_rad ? format_text_number(*s.speed_rad * kRadToDeg) : std::string("-"));
    if (matrix) {
      out << "  " << format_text_number(path.details[n].raw_check.det) << "  "
          << format_text_number(path.details[n].raw_check.frobenius_error);
    }
    out << "\n";
  }
  out << "(" << kSpeedNote << ";\n " << kSignNote << ")\n";
  if (!labels.explain || !explains(request)) return;
  const double theta_deg = path.arc.theta_rad * kRadToDeg;
  out << "explain      q1 . q2 = " << format_text_number(path.dot);
  if (path.arc.negated)
    out << "   (< 0: the shortest arc runs to -q2, so cos theta = " << format_text_number(-path.dot) << ")";
  out << "\n";
  out << "theta        acos(" << format_text_number(std::cos(path.arc.theta_rad))
      << ") = " << format_text_number(theta_deg)
      << " degrees: the angle between q1 and q2 on the unit sphere of quaternions,\n"
      << "             half the " << format_text_number(2.0 * theta_deg) << "-degree rotation between them\n";
  if (request.method == PathMethod::slerp) {
    out << "t  w1 = sin((1 - t) theta) / sin theta  w2 = sin(t theta) / sin theta   (q(t) = w1 q1 + w2 "
        << (path.arc.negated ? "(-q2)" : "q2") << ")\n";
    for (size_t n = 0; n < path.samples.size(); ++n) {
      out << format_text_number(path.samples[n].t) << "  " << format_text_number(path.details[n].slerp_weights.from)
          << "  " << format_text_number(path.details[n].slerp_weights.to) << "\n";
    }
  } else {
    out << "t  |(1 - t) q1 + t q2|   (nlerp divides by this length: below 1 between the ends, least in the middle,\n"
        << "                         so the middle samples are pushed out furthest and the path rushes there and\n"
        << "                         is slow at the ends)\n";
    for (size_t n = 0; n < path.samples.size(); ++n) {
      out << format_text_number(path.samples[n].t) << "  " << format_text_number(path.details[n].lerp_length) << "\n";
    }
  }
}

}  // namespace qv
