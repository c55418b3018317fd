#include "cli/rotation_subcommands.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "cli/rotation_cli_args.h"
#include "math/rotation_matrix.h"
#include "math/rotation_spec.h"
#include "report/matrix_print.h"
#include "report/rotation_report.h"
#include "report/text_number.h"

namespace qv {

namespace {

struct OrthogonalityFacts {
  const char* of;  // which matrix
  glm::dmat3 m;
  glm::dmat3 m_mt, mt_m;
  double det;
  glm::dvec3 column_norms;
  glm::dvec3 column_dots;  // u . v, v . w, w . u
  double p_length, rp_length, rtp_length;
  glm::dvec3 p_dot_axes;    // p . e_x, p . e_y, p . e_z
  glm::dvec3 rp_dot_raxes;  // (R p) . u, (R p) . v, (R p) . w
};

OrthogonalityFacts facts(const char* of, const glm::dmat3& m, const glm::dvec3& p) {
  OrthogonalityFacts f;
  f.of = of;
  f.m = m;
  f.m_mt = m * glm::transpose(m);
  f.mt_m = glm::transpose(m) * m;
  f.det = glm::determinant(m);
  for (int c = 0; c < 3; ++c) {
    f.column_norms[c] = glm::length(m[c]);
    f.column_dots[c] = glm::dot(m[c], m[(c + 1) % 3]);
    f.p_dot_axes[c] = p[c];
    f.rp_dot_raxes[c] = glm::dot(m * p, m[c]);
  }
  f.p_length = glm::length(p);
  f.rp_length = glm::length(m * p);
  f.rtp_length = glm::length(glm::transpose(m) * p);
  return f;
}

bool all_finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Expected<void> rotation_change_basis(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (Expected<void> counted = require_positionals(a, 2, "change-basis", "SPEC and x,y,z"); !counted) return counted;
  const Expected<ParsedRotation> spec_parsed = parse_rotation_spec(a.positional[0]);
  if (!spec_parsed) return fail(spec_parsed.error());
  const ParsedRotation& spec = *spec_parsed;
  const Expected<glm::dvec3> point = parse_vector(a.positional[1], "point");
  if (!point) return fail(point.error());
  glm::dvec3 p = *point;
  glm::dmat3 r = quat_to_matrix(spec.rotation);
  glm::dvec3 uvw = glm::transpose(r) * p, rotated = r * p;
  if (!all_finite(uvw) || !all_finite(rotated) || !std::isfinite(glm::length(p))) {
    return usage_error("the point \"" + a.positional[1] + "\" is too large: its coordinates overflow a double");
  }
  OrthogonalityFacts f =
      spec.typed_matrix ? facts("the matrix as typed", *spec.typed_matrix, p) : facts("the rotation's matrix", r, p);
  const char* meaning =
      "p_uvw = R^T p_xyz: the same point in the coordinates of the axes u, v, w (R's columns); R p is another "
      "point, p turned by R";
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    json.key("input").value(a.positional[0]);
    json.key("point_xyz").numbers(&p[0], 3);
    json.key("point_uvw").numbers(&uvw[0], 3);
    json.key("rotated").numbers(&rotated[0], 3);
    json.key("meaning").value(meaning);
    json.key("u").numbers(&r[0][0], 3);
    json.key("v").numbers(&r[1][0], 3);
    json.key("w").numbers(&r[2][0], 3);
    json.key("matrix");
    json_matrix(json, r);
    json.key("orthogonality").begin_object();
    json.key("of").value(f.of);
    json.key("matrix");
    json_matrix(json, f.m);
    json.key("r_rt");
    json_matrix(json, f.m_mt);
    json.key("rt_r");
    json_matrix(json, f.mt_m);
    json.key("det").value(f.det);
    json.key("reflection").value(f.det < 0.0);
    json.key("column_norms").numbers(&f.column_norms[0], 3);
    json.key("column_dots").numbers(&f.column_dots[0], 3);
    json.key("length").begin_object();
    json.key("p").value(f.p_length);
    json.key("r_p").value(f.rp_length);
    json.key("rt_p").value(f.rtp_length);
    json.end_object();
    json.key("dot_products").begin_object();
    json.key("p_dot_xyz_axes").numbers(&f.p_dot_axes[0], 3);
    json.key("rp_dot_uvw_axes").numbers(&f.rp_dot_raxes[0], 3);
    json.end_object();
    json.end_object();
    json.end_object();
    out << json.str();
    return {};
  }
  out << "point_xyz    " << text_vector(p) << "\n";
  out << "point_uvw    " << text_vector(uvw) << "   (R^T p: the same point in u, v, w coordinates)\n";
  out << "rotated      " << text_vector(rotated) << "   (R p: another point, p turned by R)\n";
  out << "u            " << text_vector(r[0]) << "   (R e_x, in xyz)\n";
  out << "v            " << text_vector(r[1]) << "   (R e_y)\n";
  out << "w            " << text_vector(r[2]) << "   (R e_z)\n";
  out << "orthogonality  of " << f.of << "\n";
  text_matrix(out, "R R^T        ", f.m_mt);
  text_matrix(out, "R^T R        ", f.mt_m);
  out << "det R        " << format_text_number(f.det) << "   (+1: a rotation; -1 would be a reflection)\n";
  out << "|u| |v| |w|  " << text_vector(f.column_norms) << "\n";
  out << "u.v v.w w.u  " << text_vector(f.column_dots) << "\n";
  out << "lengths      |p| = " << format_text_number(f.p_length) << "   |R p| = " << format_text_number(f.rp_length)
      << "   |R^T p| = " << format_text_number(f.rtp_length) << "\n";
  out << "angles       p . (x, y, z) = " << text_vector(f.p_dot_axes) << "\n"
      << "             (R p) . (u, v, w) = " << text_vector(f.rp_dot_raxes) << "\n";
  return {};
}

}  // namespace qv
