// Every kernel table the machine can run (the portable one always, AVX2 + FMA where the CPU has
// them) gives the plain loops' values, to float rounding, on the Dancer's shapes and on ragged
// ones that exercise every remainder path.
#include "model/dancer_kernels.hpp"
#include "model/rng.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace groovenet;
using namespace groovenet::dancer_kernels;

namespace {
std::vector<const Table*> tables() {
  std::vector<const Table*> all{&portable()};
  if (avx2_fma()) all.push_back(avx2_fma());
  return all;
}
std::vector<float> random_values(Rng& rng, std::size_t n) {
  std::vector<float> v(n);
  for (float& x : v) x = rng.normal();
  return v;
}
// |got - want| within float rounding of a sum whose terms add up to `scale` in absolute value.
bool close(float got, double want, double scale) { return std::abs(double(got) - want) <= 1e-5 * (scale + 1.0); }
}  // namespace

TEST_CASE("Dancer kernels: the products and the tiled combination equal plain loops") {
  const int shapes[][2] = {{1, 1}, {3, 7}, {8, 8}, {17, 9}, {37, 19}, {40, 5}, {500, 52}, {52, 500}, {1560, 24}};
  for (const Table* table : tables()) {
    Rng rng(11);
    for (const auto& shape : shapes) {
      const int rows = shape[0], cols = shape[1];
      const std::vector<float> a = random_values(rng, std::size_t(rows) * cols);
      const std::vector<float> x_cols = random_values(rng, cols), x_rows = random_values(rng, rows);
      std::vector<float> y_rows = random_values(rng, rows), y_cols = random_values(rng, cols);
      const std::vector<float> y_rows0 = y_rows, y_cols0 = y_cols;
      table->add_product(a.data(), rows, cols, x_cols.data(), y_rows.data());
      table->add_transposed_product(a.data(), rows, cols, x_rows.data(), y_cols.data());
      bool ok = true;
      for (int r = 0; r < rows; ++r) {
        double want = y_rows0[r], scale = std::abs(y_rows0[r]);
        for (int c = 0; c < cols; ++c) want += double(a[std::size_t(c) * rows + r]) * x_cols[c], scale += std::abs(a[std::size_t(c) * rows + r] * x_cols[c]);
        ok = ok && close(y_rows[r], want, scale);
      }
      for (int c = 0; c < cols; ++c) {
        double want = y_cols0[c], scale = std::abs(y_cols0[c]);
        for (int r = 0; r < rows; ++r) want += double(a[std::size_t(c) * rows + r]) * x_rows[r], scale += std::abs(a[std::size_t(c) * rows + r] * x_rows[r]);
        ok = ok && close(y_cols[c], want, scale);
      }
      INFO(table->name << " " << rows << " x " << cols);
      CHECK(ok);
    }
    for (int k_count : {1, 5, 84}) {
      const int tile_count = 3;
      const std::vector<float> tiles = random_values(rng, std::size_t(tile_count) * k_count * kTile), y = random_values(rng, k_count);
      std::vector<float> out(std::size_t(tile_count) * kTile);
      table->tiled_combination(tiles.data(), y.data(), k_count, tile_count, out.data());
      bool ok = true;
      for (int t = 0; t < tile_count; ++t)
        for (int i = 0; i < kTile; ++i) {
          double want = 0, scale = 0;
          for (int k = 0; k < k_count; ++k) {
            const float b = tiles[(std::size_t(t) * k_count + k) * kTile + i];
            want += double(y[k]) * b;
            scale += std::abs(y[k] * b);
          }
          ok = ok && close(out[std::size_t(t) * kTile + i], want, scale);
        }
      INFO(table->name << " K = " << k_count);
      CHECK(ok);
    }
  }
}

TEST_CASE("Dancer kernels: the selected table is one of those the machine runs") {
  const Table& chosen = selected();
  const bool known = &chosen == &portable() || &chosen == avx2_fma();
  CHECK(known);
  MESSAGE("Dancer kernels in use: " << std::string(chosen.name));
}
