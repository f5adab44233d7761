#pragma once
// A std::vector with 64-byte aligned storage, so SoA arrays start on a cache line and the
// orientation loop can use aligned AVX-512 loads. Copyable like std::vector.

#include <cstddef>
#include <new>
#include <vector>

namespace mesosph::micro {

inline constexpr std::size_t simd_alignment = 64;
inline constexpr int simd_width_doubles = 8;

template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() noexcept = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{simd_alignment}));
  }
  void deallocate(T* p, std::size_t) noexcept {
    ::operator delete (p, std::align_val_t{simd_alignment});
  }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

inline int padded_length(int count) {
  return (count + simd_width_doubles - 1) / simd_width_doubles * simd_width_doubles;
}

}  // namespace mesosph::micro
