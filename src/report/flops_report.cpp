#include "report/flops_report.h"

#include <cstdio>
#include <string>

namespace qv {

namespace {

const char* kNote =
    "counted by running the same templated code (math/rotation_ops.h, GLM's operators) on a scalar type that "
    "counts * and / as mul, + and - as add; sin and cos are given, negation is free";
const char* kAxisAngleNote =
    "axis_angle_vector counts the lecture's own formula v + sin(phi) r x v + (1 - cos(phi)) r x (r x v): two "
    "cross products (6 mul, 3 add each), two vector scalings (3 mul each), 1 - cos(phi) (1 add) and two vector "
    "sums (3 add each) = 31; the slide's 40 is given without a derivation and is not what this formula costs";
const char* kStorageNote = "floats = sizeof of the GLM type that stores the representation / sizeof(float)";

}  // namespace

void write_flops(JsonWriter& json, const std::vector<OperationFlops>& counts,
                 const std::vector<RepresentationStorage>& storage) {
  for (const OperationFlops& op : counts) {
    json.key(op.key).begin_object();
    json.key("mul").value(op.counted.mul);
    json.key("add").value(op.counted.add);
    json.key("total").value(op.counted.total());
    if (op.lecture) {
      json.key("lecture").value(*op.lecture);
    } else {
      json.key("lecture").null();
    }
    json.key("code").value(op.description);
    json.end_object();
  }
  json.key("note").value(kNote);
  json.key("axis_angle_note").value(kAxisAngleNote);
  json.key("storage").begin_object();
  for (const RepresentationStorage& r : storage) {
    json.key(r.key).begin_object();
    json.key("floats").value(r.floats);
    if (r.lecture) {
      json.key("lecture").value(*r.lecture);
    } else {
      json.key("lecture").null();
    }
    json.key("stored_as").value(r.stored_as);
    json.end_object();
  }
  json.key("note").value(kStorageNote);
  json.end_object();
}

void print_flops(std::ostream& out, const std::vector<OperationFlops>& counts,
                 const std::vector<RepresentationStorage>& storage) {
  out << "operation              mul  add  total  lecture   code\n";
  for (const OperationFlops& op : counts) {
    char line[160];
    std::snprintf(line, sizeof line, "%-21s %4lld %4lld %6lld  %7s   ", op.key, op.counted.mul, op.counted.add,
                  op.counted.total(), op.lecture ? std::to_string(*op.lecture).c_str() : "-");
    out << line << op.description << "\n";
  }
  out << "(" << kNote << ";\n " << kAxisAngleNote << ")\n";
  out << "\nrepresentation      floats  lecture   stored as\n";
  for (const RepresentationStorage& r : storage) {
    char line[160];
    std::snprintf(line, sizeof line, "%-19s %6d  %7s   ", r.key, r.floats,
                  r.lecture ? std::to_string(*r.lecture).c_str() : "-");
    out << line << r.stored_as << "\n";
  }
  out << "(" << kStorageNote << ")\n";
}

}  // namespace qv
