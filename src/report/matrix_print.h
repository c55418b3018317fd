// matrix_print.h: matrices as `quatview rotation` prints them: JSON as an array of rows (row-major, acting
// on column vectors), text as aligned rows under a label. Numbers as format_double (%.17g, no -0).
#pragma once

#include <ostream>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "json/json_writer.h"

namespace qv {

void json_matrix(JsonWriter& json, const glm::dmat3& m);
void json_matrix(JsonWriter& json, const glm::dmat4& m);

// The first row after `label`, the others indented to match.
void text_matrix(std::ostream& out, const std::string& label, const glm::dmat3& m);
void text_matrix(std::ostream& out, const std::string& label, const glm::dmat4& m);

// "x  y  z" and "x,y,z".
std::string text_vector(const glm::dvec3& v);
std::string spec_vector(const glm::dvec3& v);

// [w, x, y, z] as the next JSON value.
void json_quat(JsonWriter& json, const glm::dquat& q);

// "w  x  y  z" (or joined by `separator`).
std::string text_quat(const glm::dquat& q, const char* separator = "  ");

}  // namespace qv
