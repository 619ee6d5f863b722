#pragma once

// Accessors for options descriptions (options_visit.h) whose public name is
// flat while the field sits deeper: a field of a member, an array element.
// Light on purpose: options headers include it, not the JSON machinery.

#include <array>
#include <cstddef>

namespace artis::util {

/// Accessor of a field of a member: Member(&Outer::inner, &Inner::field).
template <class T, class M, class F>
struct MemberOfMember {
  M T::*outer;
  F M::*inner;
  F& operator()(T& t) const { return (t.*outer).*inner; }
  const F& operator()(const T& t) const { return (t.*outer).*inner; }
};
template <class T, class M, class F>
constexpr MemberOfMember<T, M, F> Member(M T::*outer, F M::*inner) {
  return {outer, inner};
}

/// Accessor of one element of an array member: Element(&T::local, 0).
template <class T, class F, size_t N>
struct ArrayElement {
  std::array<F, N> T::*array;
  size_t index;
  F& operator()(T& t) const { return (t.*array)[index]; }
  const F& operator()(const T& t) const { return (t.*array)[index]; }
};
template <class T, class F, size_t N>
constexpr ArrayElement<T, F, N> Element(std::array<F, N> T::*array,
                                        size_t index) {
  return {array, index};
}

}  // namespace artis::util
