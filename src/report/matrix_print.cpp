#include "report/matrix_print.h"

#include "report/text_number.h"

namespace qv {

namespace {

template <int N>
void json_rows(JsonWriter& json, const glm::mat<N, N, double>& m) {
  json.begin_array();
  for (int row = 0; row < N; ++row) {
    double values[N];
    for (int c = 0; c < N; ++c) values[c] = m[c][row];
    json.numbers(values, N);
  }
  json.end_array();
}

template <int N>
void text_rows(std::ostream& out, const std::string& label, const glm::mat<N, N, double>& m) {
  for (int row = 0; row < N; ++row) {
    out << (row == 0 ? label : std::string(label.size(), ' '));
    for (int c = 0; c < N; ++c) out << (c ? "  " : "") << format_text_number(m[c][row]);
    out << "\n";
  }
}

}  // namespace

void json_matrix(JsonWriter& json, const glm::dmat3& m) { json_rows<3>(json, m); }
void json_matrix(JsonWriter& json, const glm::dmat4& m) { json_rows<4>(json, m); }
void text_matrix(std::ostream& out, const std::string& label, const glm::dmat3& m) { text_rows<3>(out, label, m); }
void text_matrix(std::ostream& out, const std::string& label, const glm::dmat4& m) { text_rows<4>(out, label, m); }

std::string text_vector(const glm::dvec3& v) {
  return format_text_number(v.x) + "  " + format_text_number(v.y) + "  " + format_text_number(v.z);
}

std::string spec_vector(const glm::dvec3& v) {
  return format_text_number(v.x) + "," + format_text_number(v.y) + "," + format_text_number(v.z);
}

void json_quat(JsonWriter& json, const glm::dquat& q) {
  const double wxyz[4] = {q.w, q.x, q.y, q.z};
  json.numbers(wxyz, 4);
}

std::string text_quat(const glm::dquat& q, const char* separator) {
  return format_text_number(q.w) + separator + format_text_number(q.x) + separator + format_text_number(q.y) +
         separator + format_text_number(q.z);
}

}  // namespace qv
