// The partial-sum kernels of audio/spectrum_sums.hpp against the serial sums they replaced, at
// lengths around their pass sizes (tails of every length), and the rolloff's crossing.
#include "audio/spectrum_sums.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <vector>

using namespace groovenet;

namespace {
std::vector<float> values(std::size_t n, std::uint32_t seed) {
  std::vector<float> x(n);
  for (float& v : x) {
    seed = seed * 1664525u + 1013904223u;
    v = float(seed >> 8) / float(1u << 24);  // [0, 1), like a magnitude spectrum
  }
  return x;
}
}  // namespace

TEST_CASE("partial sums equal the serial sums to rounding") {
  for (std::size_t n : {0u, 1u, 3u, 7u, 8u, 9u, 15u, 16u, 17u, 33u, 1621u}) {
    CAPTURE(n);
    const std::vector<float> x = values(n, 1), y = values(n, 2);
    double s = 0, sq = 0, dot = 0, dist = 0, norm = 0, weighted = 0;
    float sf = 0, dotf = 0;
    for (std::size_t i = 0; i < n; ++i) {
      s += x[i], sq += double(x[i]) * x[i], dot += double(x[i]) * y[i];
      dist += (double(x[i]) - y[i]) * (double(x[i]) - y[i]);
      norm += x[i], weighted += double(i) * x[i];
      sf += x[i], dotf += x[i] * y[i];
    }
    const double tight = 1e-13 * (1.0 + double(n)), loose = 1e-6 * (1.0 + double(n));
    CHECK(std::fabs(sum_double(x.data(), n) - s) <= tight);
    CHECK(std::fabs(sum_squares_double(x.data(), n) - sq) <= tight);
    CHECK(std::fabs(dot_double(x.data(), y.data(), n) - dot) <= tight);
    CHECK(std::fabs(squared_distance_double(x.data(), y.data(), n) - dist) <= tight);
    CHECK(std::fabs(sum_float(x.data(), n) - sf) <= loose);
    CHECK(std::fabs(dot_float(x.data(), y.data(), n) - dotf) <= loose);
    const ShapeSums shape = shape_sums(x.data(), n);
    CHECK(std::fabs(shape.norm - norm) <= tight);
    CHECK(std::fabs(shape.weighted - weighted) <= tight * double(n + 1));
    CHECK(std::fabs(shape.energy - sq) <= tight);
    if (n > 1 && norm > 0) {
      const double scale = 1.0 / double(n - 1), c = weighted / norm * scale;
      double m2 = 0, m3 = 0, m4 = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double v = double(i) * scale - c, v2f = v * v * x[i];
        m2 += v2f, m3 += v2f * v, m4 += v2f * v * v;
      }
      const Moments m = central_moments(x.data(), n, scale, c);
      CHECK(std::fabs(m.m2 - m2) <= tight);
      CHECK(std::fabs(m.m3 - m3) <= tight);
      CHECK(std::fabs(m.m4 - m4) <= tight);
    }
  }
}

TEST_CASE("the cumulative crossing is the serial scan's bin") {
  const std::vector<float> x = values(1621, 3);
  double total = 0;
  for (float v : x) total += double(v) * v;
  for (double fraction : {0.0, 1e-9, 0.3, 0.85, 0.999999, 1.0, 2.0}) {
    CAPTURE(fraction);
    const double cutoff = fraction * total;
    std::size_t serial = x.size();
    double cumulative = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      cumulative += double(x[i]) * x[i];
      if (cumulative >= cutoff) {
        serial = i;
        break;
      }
    }
    const std::size_t found = first_cumulative_crossing(x.data(), x.size(), cutoff);
    // Equal unless the cutoff falls within rounding of a partial sum (not at these fractions,
    // except at the very end where both orders may or may not reach the total).
    if (fraction < 1.0) CHECK(found == serial);
    if (fraction > 1.0) CHECK(found == x.size());
  }
}

TEST_CASE("magnitudes and their maximum, four bins at a time and in the tail") {
  for (std::size_t n : {1u, 4u, 5u, 1621u}) {
    const std::vector<float> re = values(n, 4), im = values(n, 5);
    std::vector<std::complex<float>> bins(n);
    for (std::size_t k = 0; k < n; ++k) bins[k] = {re[k] - 0.5f, im[k] - 0.5f};
    std::vector<float> magnitude(n);
    const float peak = magnitudes(bins.data(), magnitude.data(), n);
    float expected_peak = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const float expected = std::sqrt(bins[k].real() * bins[k].real() + bins[k].imag() * bins[k].imag());
      CHECK(magnitude[k] == expected);  // the same correctly rounded square root
      expected_peak = std::max(expected_peak, expected);
    }
    CHECK(peak == expected_peak);
  }
}
