#include "model/dancer_kernels.hpp"

#include <Eigen/Core>

#include <cstdlib>
#include <cstring>

namespace groovenet::dancer_kernels {
namespace {
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXf>;
using ConstVectorMap = Eigen::Map<const Eigen::VectorXf>;
using VectorMap = Eigen::Map<Eigen::VectorXf>;

// kTile accumulators (registers): compilers vectorise the inner loop (SSE2, SIMD128).
void tiled_combination(const float* tiles, const float* y, int k_count, std::ptrdiff_t tile_count, float* out) {
  for (std::ptrdiff_t t = 0; t < tile_count; ++t) {
    float acc[kTile] = {};
    const float* b = tiles + std::size_t(t) * k_count * kTile;
    for (int k = 0; k < k_count; ++k, b += kTile) {
      const float yk = y[k];
      for (int i = 0; i < kTile; ++i) acc[i] += yk * b[i];
    }
    for (int i = 0; i < kTile; ++i) out[t * kTile + i] = acc[i];
  }
}
void add_product(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols, const float* x, float* y) {
  VectorMap(y, rows).noalias() += ConstMatrixMap(a, rows, cols) * ConstVectorMap(x, cols);
}
void add_transposed_product(const float* a, std::ptrdiff_t rows, std::ptrdiff_t cols, const float* x, float* y) {
  VectorMap(y, cols).noalias() += ConstMatrixMap(a, rows, cols).transpose() * ConstVectorMap(x, rows);
}

const Table kPortable{"portable", tiled_combination, add_product, add_transposed_product};

const Table* choose() {
  const char* forced = std::getenv("GROOVENET_DANCER_KERNELS");
  if (forced && std::strcmp(forced, "portable") == 0) return &kPortable;
  if (const Table* t = avx2_fma()) return t;
  return &kPortable;
}
}  // namespace

const Table& portable() { return kPortable; }

const Table* avx2_fma() {
#if defined(__x86_64__) || defined(_M_X64)
  if (!avx2_fma_table) return nullptr;
  __builtin_cpu_init();  // in case this runs before the static constructors
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? avx2_fma_table : nullptr;
#else
  return nullptr;
#endif
}

const Table& selected() {
  static const Table* const table = choose();  // thread-safe, once
  return *table;
}

}  // namespace groovenet::dancer_kernels
