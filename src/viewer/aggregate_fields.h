// aggregate_fields.h: the members of a plain struct (an aggregate: no constructors, no base classes, no
// C arrays, no bit-fields) visited in declaration order without naming them: field_count<T>() counts them at
// compile time and for_each_field(value, f) calls f on each. The scene's cache key is derived this way
// (scene_params.h), so a member added to the draw parameters is part of the key with no second edit.
// Up to kMaxFields members (the unpacking below is written out once per count: C++17 has no other way).
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

namespace qv {
namespace aggregate_detail {

// Converts to any member type: T{AnyMember...} is well-formed for as many of them as T has members.
struct AnyMember {
  template <typename T>
  operator T() const;  // NOLINT(google-explicit-constructor): named only in unevaluated contexts
};

template <typename T, typename Indices, typename = void>
struct BraceConstructible : std::false_type {};
template <typename T, std::size_t... I>
struct BraceConstructible<T, std::index_sequence<I...>,
                          std::void_t<decltype(T{(static_cast<void>(I), AnyMember{})...})>> : std::true_type {};

template <typename T, std::size_t N>
constexpr std::size_t count_from() {
  if constexpr (BraceConstructible<T, std::make_index_sequence<N + 1>>::value)
    return count_from<T, N + 1>();
  else
    return N;
}

}  // namespace aggregate_detail

inline constexpr std::size_t kMaxFields = 32;

template <typename T>
constexpr std::size_t field_count() {
  static_assert(std::is_aggregate_v<T>, "field_count needs a plain struct");
  return aggregate_detail::count_from<T, 0>();
}

// f(const Member&) for every member of `value`, in declaration order.
// clang-format off
template <typename T, typename F>
void for_each_field(const T& value, F&& f) {
  constexpr std::size_t kCount = field_count<T>();
  static_assert(kCount >= 1 && kCount <= kMaxFields, "for_each_field: a struct of 1 to kMaxFields members");
  if constexpr (kCount == 1) {
    const auto& [m0] = value;
    (f(m0));
  } else if constexpr (kCount == 2) {
    const auto& [m0, m1] = value;
    (f(m0), f(m1));
  } else if constexpr (kCount == 3) {
    const auto& [m0, m1, m2] = value;
    (f(m0), f(m1), f(m2));
  } else if constexpr (kCount == 4) {
    const auto& [m0, m1, m2, m3] = value;
    (f(m0), f(m1), f(m2), f(m3));
  } else if constexpr (kCount == 5) {
    const auto& [m0, m1, m2, m3, m4] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4));
  } else if constexpr (kCount == 6) {
    const auto& [m0, m1, m2, m3, m4, m5] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5));
  } else if constexpr (kCount == 7) {
    const auto& [m0, m1, m2, m3, m4, m5, m6] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6));
  } else if constexpr (kCount == 8) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7));
  } else if constexpr (kCount == 9) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8));
  } else if constexpr (kCount == 10) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9));
  } else if constexpr (kCount == 11) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10));
  } else if constexpr (kCount == 12) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11));
  } else if constexpr (kCount == 13) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12));
  } else if constexpr (kCount == 14) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13));
  } else if constexpr (kCount == 15) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14));
  } else if constexpr (kCount == 16) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15));
  } else if constexpr (kCount == 17) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16));
  } else if constexpr (kCount == 18) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17));
  } else if constexpr (kCount == 19) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18));
  } else if constexpr (kCount == 20) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19));
  } else if constexpr (kCount == 21) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20));
  } else if constexpr (kCount == 22) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21));
  } else if constexpr (kCount == 23) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22));
  } else if constexpr (kCount == 24) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23));
  } else if constexpr (kCount == 25) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23, m24] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23), f(m24));
  } else if constexpr (kCount == 26) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23, m24, m25] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23), f(m24), f(m25));
  } else if constexpr (kCount == 27) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23, m24, m25, m26] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23), f(m24), f(m25), f(m26));
  } else if constexpr (kCount == 28) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23, m24, m25, m26, m27] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23), f(m24), f(m25), f(m26), f(m27));
  } else if constexpr (kCount == 29) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23, m24, m25, m26, m27, m28] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23), f(m24), f(m25), f(m26), f(m27), f(m28));
  } else if constexpr (kCount == 30) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23, m24, m25, m26, m27, m28, m29] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23), f(m24), f(m25), f(m26), f(m27), f(m28), f(m29));
  } else if constexpr (kCount == 31) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23, m24, m25, m26, m27, m28, m29, m30] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23), f(m24), f(m25), f(m26), f(m27), f(m28), f(m29), f(m30));
  } else if constexpr (kCount == 32) {
    const auto& [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15, m16, m17, m18, m19, m20, m21, m22, m23, m24, m25, m26, m27, m28, m29, m30, m31] = value;
    (f(m0), f(m1), f(m2), f(m3), f(m4), f(m5), f(m6), f(m7), f(m8), f(m9), f(m10), f(m11), f(m12), f(m13), f(m14), f(m15), f(m16), f(m17), f(m18), f(m19), f(m20), f(m21), f(m22), f(m23), f(m24), f(m25), f(m26), f(m27), f(m28), f(m29), f(m30), f(m31));
  }
}
// clang-format on

}  // namespace qv
