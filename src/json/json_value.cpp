#include "json/json_value.h"

#include <string_view>
#include <unordered_set>

namespace qv {
namespace {

// True when `value` or something in it repeats a key; then `segments` holds the path to it, innermost
// first. The path is built only on the way out of a find, so a clean document costs no strings.
bool find_repeated_key(const JsonValue& value, std::vector<std::string>* segments) {
  if (value.kind == JsonValue::Kind::array) {
    for (std::size_t i = 0; i < value.array.size(); ++i) {
      if (find_repeated_key(value.array[i], segments)) {
        segments->push_back("[" + std::to_string(i) + "]");
        return true;
      }
    }
    return false;
  }
  if (value.kind != JsonValue::Kind::object) return false;
  std::unordered_set<std::string_view> seen;
  seen.reserve(value.object.size());
  for (const auto& [key, member] : value.object) {
    if (!seen.insert(key).second) {
      segments->push_back("." + key);
      return true;
    }
  }
  for (const auto& [key, member] : value.object) {
    if (find_repeated_key(member, segments)) {
      segments->push_back("." + key);
      return true;
    }
  }
  return false;
}

}  // namespace

const JsonValue* JsonValue::find(const std::string& key) const {
  if (kind != Kind::object) return nullptr;
  for (const auto& [name, value] : object)
    if (name == key) return &value;
  return nullptr;
}

std::string first_repeated_key(const JsonValue& value) {
  std::vector<std::string> segments;
  if (!find_repeated_key(value, &segments)) return {};
  std::string path;
  for (auto segment = segments.rbegin(); segment != segments.rend(); ++segment) path += *segment;
  if (!path.empty() && path[0] == '.') path.erase(0, 1);
  return path;
}

const char* kind_name(JsonValue::Kind kind) {
  switch (kind) {
    case JsonValue::Kind::null: return "null";
    case JsonValue::Kind::boolean: return "boolean";
    case JsonValue::Kind::number: return "number";
    case JsonValue::Kind::string: return "string";
    case JsonValue::Kind::array: return "array";
    case JsonValue::Kind::object: return "object";
  }
  return "?";
}

}  // namespace qv
