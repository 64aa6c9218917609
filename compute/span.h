// A read-only view of contiguous elements (C++17 has no std::span): internal helpers take one so
// that callers pass arrays, vectors or braced lists without a copy or an allocation.
#pragma once
#include <array>
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace svgen {

template <class T>
struct Span {
    const T* ptr = nullptr;
    size_t count = 0;
    Span() = default;
    Span(const T* p, size_t n) : ptr(p), count(n) {}
    // A braced list lives until the end of the call it is passed to: a Span of it is a parameter only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winit-list-lifetime"
#endif
    Span(std::initializer_list<T> l) : ptr(l.begin()), count(l.size()) {}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
    template <class A>
    Span(const std::vector<T, A>& v) : ptr(v.data()), count(v.size()) {}
    template <size_t N>
    Span(const std::array<T, N>& a) : ptr(a.data()), count(N) {}
    const T* begin() const { return ptr; }
    const T* end() const { return ptr + count; }
    size_t size() const { return count; }
    bool empty() const { return count == 0; }
    const T& operator[](size_t i) const { return ptr[i]; }
};

}  // namespace svgen
