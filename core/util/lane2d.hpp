#pragma once
// Two doubles in one register (SSE2 natively, SIMD128 in WASM), through the vector extension
// that GCC and clang share, for sums over float arrays that are accumulated in double. A serial
// double sum is a chain of dependent adds (4 cycles each) that the compiler may not reorder;
// several of these vectors as partial sums let the adds overlap. Changing the order of a sum
// changes its last bits only.
#include <cstring>

namespace groovenet {

using Double2 = double __attribute__((vector_size(16)));
using Float2 = float __attribute__((vector_size(8)));

inline Double2 splat2d(double c) { return Double2{c, c}; }
// Two floats from p (unaligned), widened to double.
inline Double2 load2d(const float* p) {
  Float2 v;
  std::memcpy(&v, p, sizeof v);
  return __builtin_convertvector(v, Double2);
}
inline double sum2d(Double2 v) { return v[0] + v[1]; }

}  // namespace groovenet
