#pragma once
// Four floats in one register (SSE natively, SIMD128 in WASM), through the vector extension that
// GCC and clang share, for the few loops the compilers do not vectorise by themselves. Without a
// SIMD target the compiler lowers each operation to four scalar ones. Each lane is computed with
// the same operations in the same order as the scalar code would, so results are bit for bit
// those of the scalar loop.
#include <cmath>
#include <cstring>
#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace groovenet {

using Lane4 = float __attribute__((vector_size(16)));
// What comparisons of Lane4 give: -1 (all bits set) where true, 0 where false.
using Mask4 = int __attribute__((vector_size(16)));

inline Lane4 splat4(float c) { return Lane4{c, c, c, c}; }
inline Lane4 load4(const float* p) {
  Lane4 v;
  std::memcpy(&v, p, sizeof v);  // unaligned load
  return v;
}
inline void store4(float* p, Lane4 v) { std::memcpy(p, &v, sizeof v); }
// Square root of each lane, correctly rounded like std::sqrt (one instruction where there is
// one: GCC keeps a scalar std::sqrt loop scalar because of errno).
inline Lane4 sqrt4(Lane4 v) {
#if defined(__wasm_simd128__)
  return Lane4(wasm_f32x4_sqrt(v128_t(v)));
#elif defined(__SSE2__)
  return Lane4(_mm_sqrt_ps(__m128(v)));
#else
  return Lane4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}

}  // namespace groovenet
