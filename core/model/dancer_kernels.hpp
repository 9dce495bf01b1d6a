#pragma once
// The Dancer's hot loops behind one table of functions, chosen once at run time: a portable
// table (Eigen, SSE2 natively, SIMD128 in WASM) everywhere, and on x86-64 CPUs with AVX2 and FMA
// a table of hand-written loops compiled for them (dancer_kernels_avx2.cpp, the one file built
// with -mavx2 -mfma). Eigen picks its packet width from the compiler's flags, so the shipped
// portable binary would otherwise never use the 8-wide units; building all of it with
// -march=x86-64-v3 would make it refuse older CPUs. All matrices are column-major.
#include <cstddef>

namespace groovenet::dancer_kernels {

// The tiled basis: tile t holds entries [t*kTile, (t+1)*kTile) of each of the K matrices M_k,
// k after k (K * kTile floats), so that M = sum_k y_k M_k is one in-order stream (dancer.hpp).
constexpr int kTile = 32;

struct Table {
  const char* name;
  // out[t*kTile + i] = sum_k y[k] * tiles[(t*k_count + k)*kTile + i] for t < tile_count.
  void (*tiled_combination)(const float* tiles, const float* y, int k_count, std::ptrdiff_t tile_count, float* out);
  // y += A x, A rows x cols.
  void (*add_product)(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols, const float* x, float* y);
  // y += A' x, A rows x cols (y has cols values).
  void (*add_transposed_product)(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols, const float* x, float* y);
};

const Table& portable();
// Defined in dancer_kernels_avx2.cpp: its table, or nullptr where it was built without AVX2 and
// FMA. Use avx2_fma(), which also asks the CPU.
extern const Table* const avx2_fma_table;
// The AVX2 + FMA table, or nullptr where it was not compiled (not x86-64, WASM) or the CPU
// lacks AVX2 or FMA.
const Table* avx2_fma();
// What the Dancer uses: the AVX2 + FMA table where available, else the portable one. The
// environment variable GROOVENET_DANCER_KERNELS=portable forces the portable table (to measure
// or test it on an AVX2 machine). Decided on the first call.
const Table& selected();

}  // namespace groovenet::dancer_kernels
