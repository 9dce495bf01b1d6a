#include "audio/spectrum_sums.hpp"

#include "util/lane2d.hpp"
#include "util/lane4.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet {
namespace {
// Double sums take eight floats a pass: four two-lane partial sums, enough to cover the add's
// latency. The tail (fewer than eight values) is added one by one at the end.
constexpr std::size_t kDoubleStep = 8;
// Float sums take sixteen floats a pass: four four-lane partial sums.
constexpr std::size_t kFloatStep = 16;

double total(const Double2 (&acc)[4]) { return sum2d((acc[0] + acc[1]) + (acc[2] + acc[3])); }
float total(const Lane4 (&acc)[4]) {
  const Lane4 v = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  return (v[0] + v[1]) + (v[2] + v[3]);
}

// Runs term(i) -> Double2 for the pairs i, i + 1 of the whole passes and returns the sum, with
// `i` left at the first value of the tail.
template <class Term>
double double_sum(std::size_t n, std::size_t& i, Term term) {
  Double2 acc[4] = {};
  for (i = 0; i + kDoubleStep <= n; i += kDoubleStep) {
    for (int a = 0; a < 4; ++a) acc[a] += term(i + 2 * std::size_t(a));
  }
  return total(acc);
}
template <class Term>
float float_sum(std::size_t n, std::size_t& i, Term term) {
  Lane4 acc[4] = {};
  for (i = 0; i + kFloatStep <= n; i += kFloatStep) {
    for (int a = 0; a < 4; ++a) acc[a] += term(i + 4 * std::size_t(a));
  }
  return total(acc);
}
}  // namespace

double sum_double(const float* x, std::size_t n) {
  std::size_t i;
  double s = double_sum(n, i, [&](std::size_t k) { return load2d(x + k); });
  for (; i < n; ++i) s += x[i];
  return s;
}

double sum_squares_double(const float* x, std::size_t n) {
  std::size_t i;
  double s = double_sum(n, i, [&](std::size_t k) {
    const Double2 v = load2d(x + k);
    return v * v;
  });
  for (; i < n; ++i) s += double(x[i]) * x[i];
  return s;
}

double dot_double(const float* x, const float* y, std::size_t n) {
  std::size_t i;
  double s = double_sum(n, i, [&](std::size_t k) { return load2d(x + k) * load2d(y + k); });
  for (; i < n; ++i) s += double(x[i]) * y[i];
  return s;
}

double squared_distance_double(const float* x, const float* y, std::size_t n) {
  std::size_t i;
  double s = double_sum(n, i, [&](std::size_t k) {
    const Double2 d = load2d(x + k) - load2d(y + k);
    return d * d;
  });
  for (; i < n; ++i) {
    const double d = double(x[i]) - y[i];
    s += d * d;
  }
  return s;
}

float sum_float(const float* x, std::size_t n) {
  std::size_t i;
  float s = float_sum(n, i, [&](std::size_t k) { return load4(x + k); });
  for (; i < n; ++i) s += x[i];
  return s;
}

float dot_float(const float* x, const float* y, std::size_t n) {
  std::size_t i;
  float s = float_sum(n, i, [&](std::size_t k) { return load4(x + k) * load4(y + k); });
  for (; i < n; ++i) s += x[i] * y[i];
  return s;
}

std::size_t first_cumulative_crossing(const float* x, std::size_t n, double cutoff) {
  constexpr std::size_t kBlock = 32;
  double cumulative = 0.0;
  std::size_t i = 0;
  for (; i + kBlock <= n; i += kBlock) {
    const double block = sum_squares_double(x + i, kBlock);
    if (cumulative + block >= cutoff) break;
    cumulative += block;
  }
  // Serially from the block that may cross (a rounding of the block sum may also say so when
  // it does not: the scan then goes on past it).
  for (; i < n; ++i) {
    cumulative += double(x[i]) * x[i];
    if (cumulative >= cutoff) return i;
  }
  return n;
}

float magnitudes(const std::complex<float>* bins, float* magnitude, std::size_t n) {
  // complex<float> is two floats, real then imaginary: four bins are two Lane4s, split into
  // their real and imaginary parts by shuffles.
  const float* z = reinterpret_cast<const float*>(bins);
  Lane4 peak = splat4(0.0f);
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const Lane4 a = load4(z + 2 * k), b = load4(z + 2 * k + 4);
    const Lane4 re = __builtin_shufflevector(a, b, 0, 2, 4, 6), im = __builtin_shufflevector(a, b, 1, 3, 5, 7);
    const Lane4 m = sqrt4(re * re + im * im);
    store4(magnitude + k, m);
    peak = peak < m ? m : peak;
  }
  float largest = std::max(std::max(peak[0], peak[1]), std::max(peak[2], peak[3]));
  for (; k < n; ++k) {
    magnitude[k] = std::sqrt(bins[k].real() * bins[k].real() + bins[k].imag() * bins[k].imag());
    largest = std::max(largest, magnitude[k]);
  }
  return largest;
}

void squares(const float* x, float* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = x[i] * x[i];
}

ShapeSums shape_sums(const float* x, std::size_t n) {
  // Two-lane partial sums of the three, positions k as doubles (exact) stepping by two.
  Double2 norm[2] = {}, weighted[2] = {}, energy[2] = {};
  Double2 k = Double2{0.0, 1.0};
  const Double2 two = splat2d(2.0);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (int a = 0; a < 2; ++a) {
      const Double2 v = load2d(x + i + 2 * std::size_t(a));
      norm[a] += v;
      weighted[a] += k * v;
      energy[a] += v * v;
      k += two;
    }
  }
  ShapeSums s;
  s.norm = sum2d(norm[0] + norm[1]);
  s.weighted = sum2d(weighted[0] + weighted[1]);
  s.energy = sum2d(energy[0] + energy[1]);
  for (; i < n; ++i) {
    const double v = x[i];
    s.norm += v;
    s.weighted += double(i) * v;
    s.energy += v * v;
  }
  return s;
}

Moments central_moments(const float* x, std::size_t n, double scale, double c) {
  Double2 m2[2] = {}, m3[2] = {}, m4[2] = {};
  Double2 k = Double2{0.0, 1.0};
  const Double2 two = splat2d(2.0), scale2 = splat2d(scale), c2 = splat2d(c);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (int a = 0; a < 2; ++a) {
      const Double2 v = k * scale2 - c2;
      const Double2 v2f = v * v * load2d(x + i + 2 * std::size_t(a));
      m2[a] += v2f;
      m3[a] += v2f * v;
      m4[a] += v2f * v * v;
      k += two;
    }
  }
  Moments m;
  m.m2 = sum2d(m2[0] + m2[1]);
  m.m3 = sum2d(m3[0] + m3[1]);
  m.m4 = sum2d(m4[0] + m4[1]);
  for (; i < n; ++i) {
    const double v = double(i) * scale - c;
    const double v2f = v * v * x[i];
    m.m2 += v2f;
    m.m3 += v2f * v;
    m.m4 += v2f * v * v;
  }
  return m;
}

}  // namespace groovenet
