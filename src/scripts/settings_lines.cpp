#include "scripts/settings_lines.h"

namespace qv {
namespace {

std::string choice_list(const SettingField& f) {
  std::string list;
  for (int i = 0; i < f.choice_count; ++i) list += std::string(i ? ", " : "") + f.choice_name(i);
  return list;
}

bool parse_field(LineParser& p, const SettingField& f, SettingValues& values) {
  switch (f.kind) {
    case SettingKind::choice: {
      std::string word;
      if (!p.string(f.name, &word)) return false;
      for (int i = 0; i < f.choice_count; ++i) {
        if (word != f.choice_name(i)) continue;
        f.set(values, i);
        return true;
      }
      return p.fail("bad " + std::string(f.name) + " " + json_quote(word) + " (one of " + choice_list(f) + ")");
    }
    case SettingKind::flag: {
      bool on = false;
      if (!p.boolean(f.name, &on)) return false;
      f.set(values, on ? 1.0 : 0.0);
      return true;
    }
    case SettingKind::number: {
      float v = 0.0f;
      if (!p.float_number(f.name, &v)) return false;
      if (const Expected<void> ok = check_setting(f, v); !ok) return p.fail(ok.error().message);
      f.set(values, v);
      return true;
    }
  }
  return false;
}

}  // namespace

bool parse_settings_line(LineParser& p, SettingsChange* change) {
  for (const auto& [key, value] : p.object().object) {
    if (key == "t" || key == "event") continue;
    const SettingField* field = find_setting(key);
    if (!field) return p.fail("unknown setting " + json_quote(key) + " in a set event");
    if (!parse_field(p, *field, change->values)) return false;
    change->fields |= setting_bit(key);
  }
  if (change->fields == 0) return p.fail("a set event names no setting");
  return true;
}

void write_settings_fields(JsonWriter& json, const SettingsChange& change) {
  const std::vector<SettingField>& fields = setting_fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (!(change.fields & (SettingBits(1) << i))) continue;
    const SettingField& f = fields[i];
    const double v = f.get(change.values);
    json.key(f.name);
    switch (f.kind) {
      case SettingKind::choice: json.value(f.choice_name(static_cast<int>(v))); break;
      case SettingKind::flag: json.value(v != 0.0); break;
      case SettingKind::number: json.value_shortest_float(static_cast<float>(v)); break;
    }
  }
}

std::string format_settings_object(const TrackballSettings& settings) {
  JsonWriter json(false);
  json.begin_object();
  write_settings_fields(json, change_all(SettingValues{settings}, false));
  json.end_object();
  return json.str();
}

}  // namespace qv
