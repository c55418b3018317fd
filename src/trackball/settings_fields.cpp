#include "trackball/settings_fields.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>

namespace qv {
namespace {

// --- Building rows from member pointers ---

template <typename>
struct MemberOf;
template <typename Owner, typename T>
struct MemberOf<T Owner::*> {
  using owner = Owner;
  using type = T;
};

// The member M (of TrackballSettings or of SettingValues itself) inside a SettingValues.
template <auto M, typename Values>
auto& member(Values& v) {
  if constexpr (std::is_same_v<typename MemberOf<decltype(M)>::owner, TrackballSettings>)
    return v.trackball.*M;
  else
    return v.*M;
}

template <auto M>
constexpr bool kOfTrackball = std::is_same_v<typename MemberOf<decltype(M)>::owner, TrackballSettings>;

template <auto M>
SettingField choice(const char* name, int count, const char* description) {
  using Enum = typename MemberOf<decltype(M)>::type;
  return {name,
          SettingKind::choice,
          kOfTrackball<M>,
          count,
          [](int value) { return name_of(static_cast<Enum>(value)); },
          0.0f,
          0.0f,
          "",
          description,
          [](const SettingValues& v) { return static_cast<double>(static_cast<int>(member<M>(v))); },
          [](SettingValues& v, double x) { member<M>(v) = static_cast<Enum>(static_cast<int>(x)); }};
}

template <auto M>
SettingField flag(const char* name, const char* description) {
  return {name,
          SettingKind::flag,
          kOfTrackball<M>,
          0,
          nullptr,
          0.0f,
          0.0f,
          "",
          description,
          [](const SettingValues& v) { return member<M>(v) ? 1.0 : 0.0; },
          [](SettingValues& v, double x) { member<M>(v) = x != 0.0; }};
}

template <auto M>
SettingField number(const char* name, float min, float max, const char* unit, const char* description) {
  return {name,
          SettingKind::number,
          kOfTrackball<M>,
          0,
          nullptr,
          min,
          max,
          unit,
          description,
          [](const SettingValues& v) { return static_cast<double>(member<M>(v)); },
          [](SettingValues& v, double x) { member<M>(v) = static_cast<float>(x); }};
}

using TS = TrackballSettings;

// --- The table ---
const std::vector<SettingField> kFields = {
    choice<&TS::mode>("variant", 3,
                      "absolute: rotation(press point → current point) · press orientation, path independent; "
                      "incremental: rotation(previous → current) accumulated; turntable: no ball — horizontal motion "
                      "turns about the model's up axis, vertical about the screen's horizontal axis, a ball radius of "
                      "motion a quarter turn (× gain); the model never rolls"),
    choice<&TS::angle>("angle", 2,
                       "single: the arc angle between the two ball points (× gain); doubled: Shoemake's q = p₁·p₀*, "
                       "twice the arc angle, exactly transitive"),
    choice<&TS::surface>("surface", 3,
                         "bell: Bell's hyperbolic sheet z = r²/2d beyond d = r/√2; sphere: points outside the "
                         "silhouette go to the rim; arcball: Shoemake's arcball (the sphere, always with the doubled "
                         "angle: `angle` then reads `\"doubled\"` in STATE.json and later set lines)"),
    choice<&TS::ball>("ball", 2,
                      "circle: one radius, so equal drags give equal angles in every direction; ellipse: x and y "
                      "normalised by the width and height separately"),
    number<&TS::radius_fraction>(
        "radius_fraction", 0.05f, 10.0f, "",
        "ball radius as a fraction of half the shorter window side (ellipse: of each half side); the default is "
        "the one without a model. With a model loaded and the viewer's \"ball = model silhouette\" on (the "
        "default), the ball is fitted to the model's projected bounding sphere instead, and that fit is what "
        "replays use and STATE.json reports: 0.9194288 for the bundled model (replaced on every frame while the fit "
        "is on, so a `set` value shows only without a model or with the fit off in the Trackball panel)"),
    number<&TS::gain>("gain", 0.01f, 100.0f, "", "multiplies the drag angle"),
    flag<&TS::spin>("spin",
                    "keep turning after a flick: the pointer moved in the last 50 ms before release, faster than "
                    "`flick_min_deg_s`"),
    number<&TS::spin_half_life_s>("half_life_s", 0.0f, 3600.0f, " seconds",
                                  "the spin's speed halves every this many seconds; 0 spins at constant speed"),
    number<&TS::max_spin_deg_s>("max_spin_deg_s", 0.0f, 100000.0f, "", "spin speed clamp, degrees per second"),
    number<&TS::snap_deg>("snap_deg", 0.0f, 45.0f, " degrees",
                          "while the drag axis is within this angle of a coordinate axis of the frame, use that axis "
                          "exactly; 0 = off"),
    choice<&TS::frame>("frame", 2,
                       "whose coordinate axes snapping, Shift and spin use: the scene's (the drag rotation applied "
                       "last) or the model's own (applied first)"),
    number<&TS::snap_duration_s>("snap_duration_s", 0.0f, 60.0f, " seconds",
                                 "duration of the `snap` animation; 0 = instant"),
    flag<&TS::skip_back_transform>(
        "skip_back_transform",
        "teaching, wrong on purpose: the drag axis (camera space) is used as if it were in the frame's coordinates, "
        "skipping the turn back into world or object coordinates; visible in the `object` frame (or with a tilted "
        "camera). The Trackball panel shows the right rotation beside it"),
    choice<&TS::up_axis>("up_axis", 2,
                         "the model's axis the turntable keeps vertical on screen, and the one the upright action "
                         "(key `t`) stands up"),
    flag<&TS::clamp_elevation>("clamp_elevation",
                               "turntable: the up axis stops where it points at or away from the viewer (no going "
                               "over the top); off, a vertical drag can turn the model upside down"),
    number<&TS::flick_min_deg_s>(
        "flick_min_deg_s", 0.0f, 100000.0f, "",
        "a release turning slower than this over its last 0.1 s does not spin; 0 = any release whose pointer moved in "
        "the last 50 ms and moves the ball's rim at least 60 px/s"),
    flag<&SettingValues::interactive_frames>(
        "interactive_frames",
        "the viewer's, not the trackball's: lighter frames while the model moves, the full picture 0.05 s after it "
        "rests ([viewer.md](viewer.md#interactive-and-still-frames)); the window records it when the Model panel's "
        "checkbox changes, a replay keeps it (a headless picture is always the still frame unless `render --frame "
        "interactive`); not in STATE.json's `settings`"),
    choice<&SettingValues::camera_angle>(
        "camera_angle", 2,
        "the viewer's: three-quarter (the default) looks from 20° above and 30° to the right of the front, so a model "
        "shows its front, side and top; straight-on looks along −Z at the front exactly. The camera turns, not the "
        "model (the identity stays the identity), and the trackball's camera-space axes with it (`camera_rotation` "
        "in STATE.json). Key `v`, the Model panel, `--camera-angle`; not in STATE.json's `settings`"),
};

}  // namespace

const std::vector<SettingField>& setting_fields() { return kFields; }

const SettingField* find_setting(std::string_view name) {
  for (const SettingField& f : kFields)
    if (name == f.name) return &f;
  return nullptr;
}

Expected<void> check_setting(const SettingField& f, double value) {
  if (f.kind != SettingKind::number) return {};
  const float v = static_cast<float>(value);
  if (std::isfinite(value) && std::isfinite(v) && v >= f.min && v <= f.max) return {};
  char range[96];
  std::snprintf(range, sizeof range, " must be in [%g, %g]", f.min, f.max);
  return fail(ErrorKind::bad_input, std::string(f.name) + range + f.unit);
}

SettingBits setting_bit(std::string_view name) {
  for (std::size_t i = 0; i < kFields.size(); ++i)
    if (name == kFields[i].name) return SettingBits(1) << i;
  return 0;
}

SettingBits trackball_setting_bits() {
  SettingBits bits = 0;
  for (std::size_t i = 0; i < kFields.size(); ++i)
    if (kFields[i].kOfTrackball) bits |= SettingBits(1) << i;
  return bits;
}

SettingsChange change_all(const SettingValues& values, bool with_viewer) {
  SettingsChange change{values, 0};
  for (std::size_t i = 0; i < kFields.size(); ++i)
    if (with_viewer || kFields[i].kOfTrackball) change.fields |= SettingBits(1) << i;
  return change;
}

void apply(const SettingsChange& change, SettingValues& values) {
  for (std::size_t i = 0; i < kFields.size(); ++i)
    if (change.fields & (SettingBits(1) << i)) kFields[i].set(values, kFields[i].get(change.values));
}

SettingsChange change_between(const SettingValues& before, const SettingValues& after) {
  SettingsChange change{after, 0};
  for (std::size_t i = 0; i < kFields.size(); ++i)
    if (kFields[i].get(before) != kFields[i].get(after)) change.fields |= SettingBits(1) << i;
  return change;
}

std::vector<std::string> changed_names(const SettingsChange& change) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < kFields.size(); ++i)
    if (change.fields & (SettingBits(1) << i)) names.emplace_back(kFields[i].name);
  return names;
}

}  // namespace qv
