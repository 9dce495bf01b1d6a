// The Dancer's kernels in AVX2 + FMA (dancer_kernels.hpp). This is the one file of the core
// compiled with -mavx2 -mfma (cmake/NativeTargets.cmake, x86-64 only); the rest of the binary
// stays portable and uses this table only after the CPU said it has both (dancer_kernels.cpp
// checks; code compiled here could use VEX encodings anywhere, even in a check). Nothing here may be an
// inline function or template shared with other files: the linker could keep this file's AVX2
// copy for everyone. Hence intrinsics (never emitted out of line) and an anonymous namespace.
#include "model/dancer_kernels.hpp"

#if defined(__x86_64__) && defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>

namespace groovenet::dancer_kernels {
namespace {
constexpr int kWidth = 8;

// The kTile entries of a tile in four registers, K fused multiply-adds each.
void tiled_combination(const float* tiles, const float* y, int k_count, std::ptrdiff_t tile_count, float* out) {
  static_assert(kTile == 4 * kWidth, "a tile is four registers");
  for (std::ptrdiff_t t = 0; t < tile_count; ++t) {
    __m256 a0 = _mm256_setzero_ps(), a1 = a0, a2 = a0, a3 = a0;
    const float* b = tiles + std::size_t(t) * k_count * kTile;
    for (int k = 0; k < k_count; ++k, b += kTile) {
      const __m256 yk = _mm256_set1_ps(y[k]);
      a0 = _mm256_fmadd_ps(yk, _mm256_loadu_ps(b), a0);
      a1 = _mm256_fmadd_ps(yk, _mm256_loadu_ps(b + 8), a1);
      a2 = _mm256_fmadd_ps(yk, _mm256_loadu_ps(b + 16), a2);
      a3 = _mm256_fmadd_ps(yk, _mm256_loadu_ps(b + 24), a3);
    }
    float* o = out + t * kTile;
    _mm256_storeu_ps(o, a0);
    _mm256_storeu_ps(o + 8, a1);
    _mm256_storeu_ps(o + 16, a2);
    _mm256_storeu_ps(o + 24, a3);
  }
}

// y += A x, four columns at a time: y is read and written once per four columns, and each of
// its entries gets the columns' terms in column order.
void add_product(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols, const float* x, float* y) {
  std::ptrdiff_t c = 0;
  for (; c + 4 <= cols; c += 4) {
    const float *c0 = a + c * rows, *c1 = c0 + rows, *c2 = c1 + rows, *c3 = c2 + rows;
    const __m256 x0 = _mm256_set1_ps(x[c]), x1 = _mm256_set1_ps(x[c + 1]), x2 = _mm256_set1_ps(x[c + 2]),
                 x3 = _mm256_set1_ps(x[c + 3]);
    std::ptrdiff_t r = 0;
    for (; r + kWidth <= rows; r += kWidth) {
      __m256 acc = _mm256_loadu_ps(y + r);
      acc = _mm256_fmadd_ps(_mm256_loadu_ps(c0 + r), x0, acc);
      acc = _mm256_fmadd_ps(_mm256_loadu_ps(c1 + r), x1, acc);
      acc = _mm256_fmadd_ps(_mm256_loadu_ps(c2 + r), x2, acc);
      acc = _mm256_fmadd_ps(_mm256_loadu_ps(c3 + r), x3, acc);
      _mm256_storeu_ps(y + r, acc);
    }
    for (; r < rows; ++r) {
      float acc = y[r];
      acc = __builtin_fmaf(c0[r], x[c], acc);
      acc = __builtin_fmaf(c1[r], x[c + 1], acc);
      acc = __builtin_fmaf(c2[r], x[c + 2], acc);
      acc = __builtin_fmaf(c3[r], x[c + 3], acc);
      y[r] = acc;
    }
  }
  for (; c < cols; ++c) {
    const float* col = a + c * rows;
    const __m256 xc = _mm256_set1_ps(x[c]);
    std::ptrdiff_t r = 0;
    for (; r + kWidth <= rows; r += kWidth) _mm256_storeu_ps(y + r, _mm256_fmadd_ps(_mm256_loadu_ps(col + r), xc, _mm256_loadu_ps(y + r)));
    for (; r < rows; ++r) y[r] = __builtin_fmaf(col[r], x[c], y[r]);
  }
}

// The eight lanes' sums of eight registers, as one register (sums[i] = lanes of s[i]).
__m256 sum_lanes8(const __m256 s[8]) {
  const __m256 s01 = _mm256_hadd_ps(s[0], s[1]), s23 = _mm256_hadd_ps(s[2], s[3]);
  const __m256 s45 = _mm256_hadd_ps(s[4], s[5]), s67 = _mm256_hadd_ps(s[6], s[7]);
  const __m256 lo_hi0 = _mm256_hadd_ps(s01, s23), lo_hi1 = _mm256_hadd_ps(s45, s67);  // [low 4 | high 4] halves
  return _mm256_add_ps(_mm256_permute2f128_ps(lo_hi0, lo_hi1, 0x20), _mm256_permute2f128_ps(lo_hi0, lo_hi1, 0x31));
}
float sum_lanes(__m256 s) {
  const __m128 half = _mm_add_ps(_mm256_castps256_ps128(s), _mm256_extractf128_ps(s, 1));
  const __m128 pair = _mm_add_ps(half, _mm_movehl_ps(half, half));
  return _mm_cvtss_f32(_mm_add_ss(pair, _mm_movehdup_ps(pair)));
}

// y += A' x: eight columns at a time (eight independent chains of fused multiply-adds hide
// their latency, and each load of x serves eight columns), then four, then one.
void add_transposed_product(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols, const float* x, float* y) {
  std::ptrdiff_t c = 0;
  for (; c + 8 <= cols; c += 8) {
    const float* col = a + c * rows;
    __m256 s[8];
    for (int j = 0; j < 8; ++j) s[j] = _mm256_setzero_ps();
    std::ptrdiff_t r = 0;
    for (; r + kWidth <= rows; r += kWidth) {
      const __m256 xr = _mm256_loadu_ps(x + r);
      for (int j = 0; j < 8; ++j) s[j] = _mm256_fmadd_ps(_mm256_loadu_ps(col + j * rows + r), xr, s[j]);
    }
    float sums[8];
    _mm256_storeu_ps(sums, sum_lanes8(s));
    for (int j = 0; j < 8; ++j) {
      float tail = 0.0f;
      for (std::ptrdiff_t rr = r; rr < rows; ++rr) tail = __builtin_fmaf(col[j * rows + rr], x[rr], tail);
      y[c + j] += sums[j] + tail;
    }
  }
  for (; c < cols; ++c) {
    const float* col = a + c * rows;
    __m256 s0 = _mm256_setzero_ps(), s1 = s0;  // two chains
    std::ptrdiff_t r = 0;
    for (; r + 2 * kWidth <= rows; r += 2 * kWidth) {
      s0 = _mm256_fmadd_ps(_mm256_loadu_ps(col + r), _mm256_loadu_ps(x + r), s0);
      s1 = _mm256_fmadd_ps(_mm256_loadu_ps(col + r + kWidth), _mm256_loadu_ps(x + r + kWidth), s1);
    }
    float tail = 0.0f;
    for (; r < rows; ++r) tail = __builtin_fmaf(col[r], x[r], tail);
    y[c] += sum_lanes(_mm256_add_ps(s0, s1)) + tail;
  }
}

const Table kAvx2Fma{"avx2+fma", tiled_combination, add_product, add_transposed_product};
}  // namespace

// Data only, set before any code runs: nothing of this file executes until the dispatcher
// (built portably) has checked the CPU.
extern const Table* const avx2_fma_table = &kAvx2Fma;

}  // namespace groovenet::dancer_kernels

#else

namespace groovenet::dancer_kernels {
extern const Table* const avx2_fma_table = nullptr;  // not x86-64, or built without -mavx2 -mfma
}  // namespace groovenet::dancer_kernels

#endif
