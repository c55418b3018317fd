#include "report/change_basis_report.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "report/matrix_print.h"
#include "report/text_number.h"

namespace qv {

namespace {

const char* kMeaning =
    "p_uvw = R^T p_xyz: the same point in the coordinates of the axes u, v, w (R's columns); R p is another "
    "point, p turned by R";

ChangeBasisFacts change_basis_facts(const char* of, const glm::dmat3& m, const glm::dvec3& p) {
  ChangeBasisFacts f;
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

ChangeBasis compute_change_basis(const std::string& input, const glm::dmat3& r, const std::optional<glm::dmat3>& typed,
                                 const glm::dvec3& p) {
  ChangeBasis c;
  c.input = input;
  c.p = p;
  c.r = r;
  c.uvw = glm::transpose(r) * p;
  c.rotated = r * p;
  c.finite = all_finite(c.uvw) && all_finite(c.rotated) && std::isfinite(glm::length(p));
  c.facts =
      typed ? change_basis_facts("the matrix as typed", *typed, p) : change_basis_facts("the rotation's matrix", r, p);
  return c;
}

void write_change_basis(JsonWriter& json, const ChangeBasis& c) {
  json.key("input").value(c.input);
  json.key("point_xyz").numbers(&c.p[0], 3);
  json.key("point_uvw").numbers(&c.uvw[0], 3);
  json.key("rotated").numbers(&c.rotated[0], 3);
  json.key("meaning").value(kMeaning);
  json.key("u").numbers(&c.r[0][0], 3);
  json.key("v").numbers(&c.r[1][0], 3);
  json.key("w").numbers(&c.r[2][0], 3);
  json.key("matrix");
  json_matrix(json, c.r);
  json.key("orthogonality").begin_object();
  json.key("of").value(c.facts.of);
  json.key("matrix");
  json_matrix(json, c.facts.m);
  json.key("r_rt");
  json_matrix(json, c.facts.m_mt);
  json.key("rt_r");
  json_matrix(json, c.facts.mt_m);
  json.key("det").value(c.facts.det);
  json.key("reflection").value(c.facts.det < 0.0);
  json.key("column_norms").numbers(&c.facts.column_norms[0], 3);
  json.key("column_dots").numbers(&c.facts.column_dots[0], 3);
  json.key("length").begin_object();
  json.key("p").value(c.facts.p_length);
  json.key("r_p").value(c.facts.rp_length);
  json.key("rt_p").value(c.facts.rtp_length);
  json.end_object();
  json.key("dot_products").begin_object();
  json.key("p_dot_xyz_axes").numbers(&c.facts.p_dot_axes[0], 3);
  json.key("rp_dot_uvw_axes").numbers(&c.facts.rp_dot_raxes[0], 3);
  json.end_object();
  json.end_object();
}

void print_change_basis(std::ostream& out, const ChangeBasis& c) {
  out << "point_xyz    " << text_vector(c.p) << "\n";
  out << "point_uvw    " << text_vector(c.uvw) << "   (R^T p: the same point in u, v, w coordinates)\n";
  out << "rotated      " << text_vector(c.rotated) << "   (R p: another point, p turned by R)\n";
  out << "u            " << text_vector(c.r[0]) << "   (R e_x, in xyz)\n";
  out << "v            " << text_vector(c.r[1]) << "   (R e_y)\n";
  out << "w            " << text_vector(c.r[2]) << "   (R e_z)\n";
  out << "orthogonality  of " << c.facts.of << "\n";
  text_matrix(out, "R R^T        ", c.facts.m_mt);
  text_matrix(out, "R^T R        ", c.facts.mt_m);
  out << "det R        " << format_text_number(c.facts.det) << "   (+1: a rotation; -1 would be a reflection)\n";
  out << "|u| |v| |w|  " << text_vector(c.facts.column_norms) << "\n";
  out << "u.v v.w w.u  " << text_vector(c.facts.column_dots) << "\n";
  out << "lengths      |p| = " << format_text_number(c.facts.p_length)
      << "   |R p| = " << format_text_number(c.facts.rp_length)
      << "   |R^T p| = " << format_text_number(c.facts.rtp_length) << "\n";
  out << "angles       p . (x, y, z) = " << text_vector(c.facts.p_dot_axes) << "\n"
      << "             (R p) . (u, v, w) = " << text_vector(c.facts.rp_dot_raxes) << "\n";
}

}  // namespace qv
