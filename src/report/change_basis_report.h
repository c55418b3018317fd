// change_basis_report.h: `quatview rotation change-basis SPEC x,y,z`, the lecture's (G. Zachmann,
// "Rotationen", Computer-Graphik I, University of Bremen) link between a rotation and a change of basis. R's
// columns u, v, w are the new axes written in xyz; p_uvw = R^T p_xyz = (u . p, v . p, w . p) is the *same*
// point in uvw coordinates, while R p is a *different* point, p turned by R. Beside them, the orthogonality
// facts of the matrix (the one typed for matrix: and basis:, else the rotation's): R R^T = R^T R = I,
// det R = +1 (-1 would be a reflection), unit columns at right angles, lengths and dot products (angles)
// preserved. JSON members for the object the caller opened, or text lines (text_number.h).
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "json/json_writer.h"

namespace qv {

struct ChangeBasisFacts {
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

struct ChangeBasis {
  std::string input;  // the SPEC as typed
  glm::dvec3 p{0.0}, uvw{0.0}, rotated{0.0};
  glm::dmat3 r{1.0};
  ChangeBasisFacts facts;
  bool finite = true;  // false when the point's coordinates overflow a double
};

// r the rotation's matrix; typed the matrix as typed, if any (its facts are shown then).
ChangeBasis compute_change_basis(const std::string& input, const glm::dmat3& r, const std::optional<glm::dmat3>& typed,
                                 const glm::dvec3& p);

void write_change_basis(JsonWriter& json, const ChangeBasis& c);
void print_change_basis(std::ostream& out, const ChangeBasis& c);

}  // namespace qv
