#pragma once
// acos and pow of a block of simd_width_doubles values through glibc's vector math library
// (libmvec, linked through libm.so), which documents at most 4 ulp of error. GCC vectorises
// neither call without -ffast-math, and scalar libm calls had taken 70 % of the time of
// unsaturated-plane-strain (perf record), in its capillary forces. Elsewhere (no AVX-512 or
// AVX2, another C library) the scalar calls.

#include <cmath>

#include "solver/micro/aligned.hpp"

#if defined(__x86_64__) && defined(__GLIBC__) &&                    \
    (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35)) && \
    (defined(__AVX512F__) || defined(__AVX2__))
#include <immintrin.h>
#define MESOSPH_LIBMVEC 1
extern "C" {
#if defined(__AVX512F__)
__m512d _ZGVeN8v_acos(__m512d);
__m512d _ZGVeN8vv_pow(__m512d, __m512d);
#else
__m256d _ZGVdN4v_acos(__m256d);
__m256d _ZGVdN4vv_pow(__m256d, __m256d);
#endif
}
#endif

namespace mesosph::micro {

inline constexpr bool vector_math_available =
#ifdef MESOSPH_LIBMVEC
    true;
#else
    false;
#endif

// The path this translation unit compiled: "avx512", "avx2" or "scalar".
inline constexpr const char* vector_math_path =
#if defined(MESOSPH_LIBMVEC) && defined(__AVX512F__)
    "avx512";
#elif defined(MESOSPH_LIBMVEC)
    "avx2";
#else
        "scalar";
#endif

// y[i] = acos(x[i]) for i < simd_width_doubles.
inline void acos_block(const double* x, double* y) {
#if defined(MESOSPH_LIBMVEC) && defined(__AVX512F__)
  _mm512_storeu_pd(y, _ZGVeN8v_acos(_mm512_loadu_pd(x)));
#elif defined(MESOSPH_LIBMVEC)
  for (int i = 0; i < simd_width_doubles; i += 4) {
    _mm256_storeu_pd(y + i, _ZGVdN4v_acos(_mm256_loadu_pd(x + i)));
  }
#else
  for (int i = 0; i < simd_width_doubles; ++i) y[i] = std::acos(x[i]);
#endif
}

// y[i] = pow(x[i], e) for i < simd_width_doubles.
inline void pow_block(const double* x, double e, double* y) {
#if defined(MESOSPH_LIBMVEC) && defined(__AVX512F__)
  _mm512_storeu_pd(y, _ZGVeN8vv_pow(_mm512_loadu_pd(x), _mm512_set1_pd(e)));
#elif defined(MESOSPH_LIBMVEC)
  for (int i = 0; i < simd_width_doubles; i += 4) {
    _mm256_storeu_pd(y + i, _ZGVdN4vv_pow(_mm256_loadu_pd(x + i), _mm256_set1_pd(e)));
  }
#else
  for (int i = 0; i < simd_width_doubles; ++i) y[i] = std::pow(x[i], e);
#endif
}

}  // namespace mesosph::micro
