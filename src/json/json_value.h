// json_value.h: a parsed JSON document. Objects keep their key order (they are small here: event-script
// lines, STATE.json, `--json` output read back by tests), so lookup is a linear scan.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace qv {

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };

  Kind kind = Kind::null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;

  bool is_null() const { return kind == Kind::null; }
  bool is_bool() const { return kind == Kind::boolean; }
  bool is_number() const { return kind == Kind::number; }
  bool is_string() const { return kind == Kind::string; }
  bool is_array() const { return kind == Kind::array; }
  bool is_object() const { return kind == Kind::object; }

  // The member named `key` of an object, or nullptr (also when this is not an object).
  const JsonValue* find(const std::string& key) const;
};

// The JSON path of the first member whose key an earlier member of the same object already has
// ("accessors[0].count"; keys compared after unescaping), or empty when no object repeats a key. RFC 8259
// leaves repeated keys to the reader and readers differ (one keeps the first value, another the last), so
// a document that two readers read is refused with this path.
std::string first_repeated_key(const JsonValue& value);

// "null", "boolean", ...: for error messages.
const char* kind_name(JsonValue::Kind kind);

}  // namespace qv
