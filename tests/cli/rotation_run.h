// rotation_run.h: `quatview rotation` run in-process for the CLI tests: its exit code and streams, the JSON
// it prints, and the rule every refusal keeps (exit 2, nothing on stdout, one line on stderr).
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/quaternion.hpp>

#include "cli/rotation_command.h"
#include "json/json_parse.h"

namespace qv::test {

struct CommandRun {
  int code;
  std::string out, err;
};

inline CommandRun run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  int code = run_rotation_command(args, out, err);
  return {code, out.str(), err.str()};
}

inline JsonValue run_json(std::vector<std::string> args) {
  args.push_back("--json");
  CommandRun r = run(args);
  EXPECT_EQ(r.code, 0) << r.err;
  Expected<JsonValue> parsed = parse_json(r.out);
  EXPECT_TRUE(parsed.has_value()) << parsed.error().message << "\n" << r.out;
  return parsed.value_or(JsonValue());
}

inline std::vector<double> numbers(const JsonValue* v) {
  std::vector<double> out;
  if (!v || !v->is_array()) return out;
  for (const JsonValue& e : v->array) out.push_back(e.number);
  return out;
}

// A matrix member ([[...], [...], [...]]) as its rows of numbers.
inline std::vector<std::vector<double>> rows(const JsonValue* v) {
  std::vector<std::vector<double>> out;
  if (v && v->is_array()) {
    for (const JsonValue& row : v->array) out.push_back(numbers(&row));
  }
  return out;
}

// A [w, x, y, z] member as a quaternion (NaN when missing, so a test comparing it fails).
inline glm::dquat quat_at(const JsonValue& v, const char* key) {
  std::vector<double> q = numbers(v.find(key));
  if (q.size() != 4) return glm::dquat(std::nan(""), 0, 0, 0);
  return glm::dquat(q[0], q[1], q[2], q[3]);
}

inline glm::dquat quat_of(const JsonValue& v) { return quat_at(v, "quat_wxyz"); }

// True when the text contains no "nan"/"inf" token (JSON would have none anyway; the table must not either).
inline bool has_no_nan(const std::string& text) {
  return text.find("nan") == std::string::npos && text.find("inf") == std::string::npos;
}

// Bad input: exit 2, nothing on stdout, exactly one line on stderr starting "quatview rotation: ".
inline void expect_one_line_exit_two(const std::vector<std::string>& args) {
  CommandRun r = run(args);
  std::string joined;
  for (const auto& a : args) joined += a + " ";
  EXPECT_EQ(r.code, 2) << joined;
  EXPECT_TRUE(r.out.empty()) << joined;
  ASSERT_FALSE(r.err.empty()) << joined;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << joined << "-> " << r.err;
  EXPECT_EQ(r.err.rfind("quatview rotation: ", 0), 0u) << r.err;
}

}  // namespace qv::test
